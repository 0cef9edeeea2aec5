// Reading YAML with locations (internal to the loader): every value read names the file, line,
// column and key path of a problem; a mapping's keys are checked against the allowed ones.
// yaml-cpp gives the tree and the marks; strictness and the messages are ours.
#pragma once

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <limits>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "torsion/error.hpp"
#include "torsion/model_spec.hpp"

namespace torsion::internal {

// The file being read, for the marks of its nodes and for errors at them.
class Context {
 public:
  explicit Context(std::string file) : file_(std::move(file)) {}

  SourceMark MarkOf(const YAML::Node& node) const {
    const YAML::Mark m = node.Mark();
    if (m.line < 0) return SourceMark{file_, 0, 0};
    return SourceMark{file_, m.line + 1, m.column + 1};
  }
  [[noreturn]] void Fail(const YAML::Node& node, const std::string& path,
                         const std::string& what) const {
    throw ModelError(MarkOf(node), path, what);
  }
  const std::string& file() const { return file_; }

 private:
  std::string file_;
};

inline std::string Join(const std::string& path, const std::string& key) {
  return path.empty() ? key : path + "." + key;
}

inline std::string Describe(const YAML::Node& node) {
  switch (node.Type()) {
    case YAML::NodeType::Map: return "a mapping";
    case YAML::NodeType::Sequence: return "a list";
    case YAML::NodeType::Scalar: return "'" + node.Scalar() + "'";
    default: return "nothing";
  }
}

// Reads one mapping whose keys are fixed by the schema.
class MapReader {
 public:
  MapReader(const Context& ctx, const YAML::Node& node, std::string path,
            std::vector<std::string> allowed)
      : ctx_(ctx), node_(node), path_(std::move(path)), allowed_(std::move(allowed)) {
    if (!node.IsMap()) ctx.Fail(node, path_, "expected a mapping, found " + Describe(node));
    std::set<std::string> seen;
    for (auto it = node.begin(); it != node.end(); ++it) {
      if (!it->first.IsScalar()) ctx.Fail(it->first, path_, "keys must be plain names");
      const std::string key = it->first.Scalar();
      if (!seen.insert(key).second) ctx.Fail(it->first, Join(path_, key), "duplicate key");
      if (std::find(allowed_.begin(), allowed_.end(), key) == allowed_.end()) {
        const std::string hint = DidYouMean(key, allowed_);
        std::string list;
        for (const auto& a : allowed_) list += (list.empty() ? "" : ", ") + a;
        ctx.Fail(it->first, Join(path_, key), "unknown key" + hint + "; allowed here: " + list);
      }
    }
  }

  bool Has(const std::string& key) const { return static_cast<bool>(node_[key]); }

  YAML::Node Required(const std::string& key) const {
    YAML::Node value = node_[key];
    if (!value) ctx_.Fail(node_, path_, "missing key '" + key + "'");
    if (value.IsNull()) ctx_.Fail(value, Join(path_, key), "has no value");
    return value;
  }
  std::string PathOf(const std::string& key) const { return Join(path_, key); }

 private:
  const Context& ctx_;
  YAML::Node node_;
  std::string path_;
  std::vector<std::string> allowed_;
};

// No physical quantity of a drivetrain model comes near this; beyond it products of two
// values (stiffness × angle, ω² × inertia) could overflow.
inline constexpr double kMaxMagnitude = 1e15;

inline bool IsIdentifier(const std::string& text) {
  if (text.empty() || !(std::isalpha(static_cast<unsigned char>(text[0])) || text[0] == '_'))
    return false;
  return std::all_of(text.begin(), text.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '_';
  });
}

inline void CheckMagnitude(const Context& ctx, const YAML::Node& node, const std::string& path,
                           double value) {
  if (std::abs(value) > kMaxMagnitude)
    ctx.Fail(node, path, "outside the supported range ±1e15, found " + Describe(node));
}

// A quoted scalar ("100") is a string in YAML: refused where a number belongs, as the command
// line refuses '"100"' — one rule for both.
inline void RefuseQuotedNumber(const Context& ctx, const YAML::Node& node,
                               const std::string& path) {
  if (node.Tag() == "!" && ParseNumberText(node.Scalar()))
    ctx.Fail(node, path,
             "expected a number, found the string \"" + node.Scalar() + "\" (remove the quotes)");
}

inline double ReadNumber(const Context& ctx, const YAML::Node& node, const std::string& path) {
  if (!node.IsScalar()) ctx.Fail(node, path, "expected a number, found " + Describe(node));
  RefuseQuotedNumber(ctx, node, path);
  const auto value = ParseNumberText(node.Scalar());
  if (!value) ctx.Fail(node, path, "expected a finite number, found " + Describe(node));
  CheckMagnitude(ctx, node, path, *value);
  return *value;
}

// A whole number that fits an int; its limits are those of the struct it fills.
inline int ReadInt(const Context& ctx, const YAML::Node& node, const std::string& path) {
  const double value = ReadNumber(ctx, node, path);
  if (value != std::floor(value))
    ctx.Fail(node, path, "expected a whole number, found " + Describe(node));
  if (std::abs(value) > std::numeric_limits<int>::max())
    ctx.Fail(node, path, "expected a whole number below 2^31, found " + Describe(node));
  return static_cast<int>(value);
}

inline std::uint64_t ReadSeed(const Context& ctx, const YAML::Node& node, const std::string& path) {
  const int value = ReadInt(ctx, node, path);
  if (value < 0) ctx.Fail(node, path, "a seed is a whole number >= 0, found " + Describe(node));
  return static_cast<std::uint64_t>(value);
}

inline std::string ReadString(const Context& ctx, const YAML::Node& node, const std::string& path) {
  if (!node.IsScalar()) ctx.Fail(node, path, "expected text, found " + Describe(node));
  return node.Scalar();
}

inline std::string ReadName(const Context& ctx, const YAML::Node& node, const std::string& path) {
  const std::string name = ReadString(ctx, node, path);
  if (!IsIdentifier(name))
    ctx.Fail(node, path, "expected a name (letters, digits, _), found " + Describe(node));
  return name;
}

inline bool ReadBool(const Context& ctx, const YAML::Node& node, const std::string& path) {
  const std::string text = ReadString(ctx, node, path);
  if (text == "true") return true;
  if (text == "false") return false;
  ctx.Fail(node, path, "expected true or false, found " + Describe(node));
}

inline ValueSpec ReadValue(const Context& ctx, const YAML::Node& node, const std::string& path) {
  if (!node.IsScalar())
    ctx.Fail(node, path, "expected a number or a parameter name, found " + Describe(node));
  ValueSpec value;
  value.mark = ctx.MarkOf(node);
  value.key_path = path;
  RefuseQuotedNumber(ctx, node, path);
  if (const auto number = ParseNumberText(node.Scalar())) {
    CheckMagnitude(ctx, node, path, *number);
    value.number = *number;
  } else if (IsIdentifier(node.Scalar())) {
    value.parameter = node.Scalar();
  } else {
    ctx.Fail(node, path, "expected a number or a parameter name, found " + Describe(node));
  }
  return value;
}

// Iterates a mapping of named entries (nodes, couplings, ...) in file order.
template <typename Fn>
void ForEachNamed(const Context& ctx, const YAML::Node& node, const std::string& path, Fn fn) {
  if (!node.IsMap()) ctx.Fail(node, path, "expected a mapping of names, found " + Describe(node));
  std::set<std::string> seen;
  for (auto it = node.begin(); it != node.end(); ++it) {
    const std::string name = ReadName(ctx, it->first, path);
    if (!seen.insert(name).second) ctx.Fail(it->first, Join(path, name), "duplicate name");
    fn(name, it->first, it->second, Join(path, name));
  }
}

}  // namespace torsion::internal
