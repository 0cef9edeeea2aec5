// ModelContentDigest: what a model file says, canonically. Keys sorted, numbers by value
// (1.0e5 and 100000 are one number), comments and layout gone, `study` left out (a run records
// the settings it resolves itself, flags included).
#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <iomanip>
#include <map>
#include <sstream>

#include "torsion/error.hpp"
#include "torsion/model_io.hpp"

namespace torsion {
namespace {

void Canonical(const YAML::Node& node, std::string& out) {
  switch (node.Type()) {
    case YAML::NodeType::Map: {
      std::map<std::string, YAML::Node> sorted;
      for (const auto& entry : node) sorted.emplace(entry.first.Scalar(), entry.second);
      out += '{';
      for (const auto& [key, value] : sorted) {
        out += '"' + key + "\":";
        Canonical(value, out);
        out += ',';
      }
      out += '}';
      return;
    }
    case YAML::NodeType::Sequence:
      out += '[';
      for (const auto& item : node) {
        Canonical(item, out);
        out += ',';
      }
      out += ']';
      return;
    case YAML::NodeType::Scalar:
      if (const auto number = ParseNumberText(node.Scalar()))
        out += ShortestText(*number);
      else
        out += '"' + node.Scalar() + '"';
      return;
    default: out += "null";
  }
}

}  // namespace

std::string ModelContentDigest(const std::string& path) {
  // The file has loaded as a model already (LoadModel): it is readable, one document, a map.
  const YAML::Node root = YAML::LoadFile(path);
  std::string text;
  YAML::Node content(YAML::NodeType::Map);
  for (const auto& entry : root)
    if (entry.first.Scalar() != "study") content[entry.first.Scalar()] = entry.second;
  Canonical(content, text);
  std::uint64_t hash = 1469598103934665603ull;  // FNV-1a, 64 bits
  for (unsigned char c : text) hash = (hash ^ c) * 1099511628211ull;
  std::ostringstream out;
  out << std::hex << std::setw(16) << std::setfill('0') << hash;
  return out.str();
}

}  // namespace torsion
