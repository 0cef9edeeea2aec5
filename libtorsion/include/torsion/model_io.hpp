/// @file
/// Reading model files. Strict: an unknown or misspelled key, a missing key, a wrong type or a
/// duplicate name is a ModelError "file:line:col: key.path: what is wrong"; nothing gets a
/// silent default except the optional keys documented in docs/reference/model.md.
#pragma once

#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "torsion/model.hpp"
#include "torsion/model_spec.hpp"

namespace torsion {

/// Reads and parses `path`. Throws ModelError (unreadable, empty, invalid YAML, schema).
ModelSpec LoadModelSpec(const std::string& path);

/// Parses YAML text; `file_name` is used in messages only.
ModelSpec ParseModelSpec(const std::string& text, const std::string& file_name);

/// Reads, parses and compiles `path`. Throws ModelError naming the file, line, column and key
/// of the first problem found.
std::shared_ptr<const Model> LoadModel(const std::string& path);

/// A JSON Schema (draft 2020-12) of the model format, made from the loader's own key tables, for
/// editors with a YAML language server (`torsion-sim --schema`, docs/model.schema.json). The
/// loader checks more than a schema can say (names that must exist, one of two keys, limits).
std::string ModelSchemaJson();

/// A digest of what the model file `path` (already loaded by LoadModel) says, the `study` block
/// left out: unchanged by comments, layout, key order or a number's spelling (1.0e5, 100000).
/// Checkpoints compare it, so an edit that changes no result does not block a resume.
std::string ModelContentDigest(const std::string& path);

/// Largest model file we read; anything bigger is refused before parsing.
inline constexpr std::size_t kMaxModelFileBytes = 1 << 20;

/// The text of the model file at `path` with new nominal values for some design parameters and a
/// new name, its relative file references (study.report.baseline, study.fit.data) rewritten to
/// hold from `new_dir`, and `header` (comment lines) on top: the file's own text otherwise, its
/// comments and layout kept. What torsion-fit writes as fitted.yaml. Throws ModelError for a
/// parameter that is not under `design:`.
std::string ModelTextWith(const std::string& path, const std::string& header,
                          const std::string& name,
                          const std::vector<std::pair<std::string, double>>& nominals,
                          const std::string& new_dir);

}  // namespace torsion
