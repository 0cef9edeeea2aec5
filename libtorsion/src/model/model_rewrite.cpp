#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "torsion/error.hpp"
#include "torsion/model_io.hpp"

namespace torsion {
namespace {

namespace fs = std::filesystem;

struct Replacement {
  std::size_t pos, length;
  std::string text;
};

// The replacement of a plain scalar's text where the file has it.
Replacement At(const std::string& text, const YAML::Node& node, const std::string& path,
               const std::string& key, std::string value) {
  const YAML::Mark mark = node.Mark();
  const std::string& scalar = node.Scalar();
  if (mark.pos < 0 || text.compare(mark.pos, scalar.size(), scalar) != 0)
    throw ModelError({path, mark.line + 1, mark.column + 1}, key,
                     "cannot rewrite a quoted or multi-line value; write it plainly");
  return {static_cast<std::size_t>(mark.pos), scalar.size(), std::move(value)};
}

}  // namespace

std::string ModelTextWith(const std::string& path, const std::string& header,
                          const std::string& name,
                          const std::vector<std::pair<std::string, double>>& nominals,
                          const std::string& new_dir) {
  std::ifstream in(path);
  if (!in) throw ModelError({path, 0, 0}, "", "cannot read the model file");
  std::stringstream buffer;
  buffer << in.rdbuf();
  const std::string text = buffer.str();
  const YAML::Node root = YAML::Load(text);
  std::vector<Replacement> changes;
  changes.push_back(At(text, root["name"], path, "name", name));
  for (const auto& [parameter, value] : nominals) {
    const YAML::Node entry = root["design"] ? root["design"][parameter] : YAML::Node();
    if (!entry || !entry["nominal"])
      throw ModelError({path, 0, 0}, "design." + parameter, "no such design parameter");
    changes.push_back(
        At(text, entry["nominal"], path, "design." + parameter + ".nominal", ShortestText(value)));
  }
  // A relative file reference holds from the model's folder; from new_dir it is another path.
  const fs::path from = fs::absolute(fs::path(path)).parent_path();
  const auto rebase = [&](const YAML::Node& node, const std::string& key) {
    if (!node || !node.IsScalar() || fs::path(node.Scalar()).is_absolute()) return;
    const fs::path target = fs::weakly_canonical(from / node.Scalar());
    changes.push_back(
        At(text, node, path, key,
           fs::relative(target, fs::weakly_canonical(fs::absolute(new_dir))).string()));
  };
  if (const YAML::Node study = root["study"]) {
    if (study["report"]) rebase(study["report"]["baseline"], "study.report.baseline");
    if (study["fit"] && study["fit"]["data"])
      for (const YAML::Node& file : study["fit"]["data"]) rebase(file, "study.fit.data");
  }
  std::sort(changes.begin(), changes.end(),
            [](const Replacement& a, const Replacement& b) { return a.pos > b.pos; });
  std::string out = text;
  for (const Replacement& change : changes) out.replace(change.pos, change.length, change.text);
  return header + out;
}

}  // namespace torsion
