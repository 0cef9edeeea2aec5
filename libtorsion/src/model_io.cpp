#include "torsion/model_io.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>
#include <optional>
#include <set>
#include <sstream>
#include <type_traits>

#include "torsion/enum_names.hpp"

namespace torsion {
namespace {

// Schema reading is the project's own competence: yaml-cpp gives the tree and the marks, this
// file gives strictness (every key accounted for) and messages that say where and what.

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

std::string Join(const std::string& path, const std::string& key) {
  return path.empty() ? key : path + "." + key;
}

std::string Describe(const YAML::Node& node) {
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
constexpr double kMaxMagnitude = 1e15;

std::optional<double> ParseNumber(const std::string& text) {
  if (text.empty()) return std::nullopt;
  errno = 0;
  char* end = nullptr;
  const double value = std::strtod(text.c_str(), &end);
  if (end != text.c_str() + text.size() || errno == ERANGE || !std::isfinite(value))
    return std::nullopt;
  // strtod also takes "inf", "nan" and hex floats; a model file has no use for them.
  if (text.find_first_of("xXnN") != std::string::npos) return std::nullopt;
  return value;
}

bool IsIdentifier(const std::string& text) {
  if (text.empty() || !(std::isalpha(static_cast<unsigned char>(text[0])) || text[0] == '_'))
    return false;
  return std::all_of(text.begin(), text.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '_';
  });
}

void CheckMagnitude(const Context& ctx, const YAML::Node& node, const std::string& path,
                    double value) {
  if (std::abs(value) > kMaxMagnitude)
    ctx.Fail(node, path, "outside the supported range ±1e15, found " + Describe(node));
}

double ReadNumber(const Context& ctx, const YAML::Node& node, const std::string& path) {
  if (!node.IsScalar()) ctx.Fail(node, path, "expected a number, found " + Describe(node));
  const auto value = ParseNumber(node.Scalar());
  if (!value) ctx.Fail(node, path, "expected a finite number, found " + Describe(node));
  CheckMagnitude(ctx, node, path, *value);
  return *value;
}

// A whole number that fits an int; its limits are those of the struct it fills.
int ReadInt(const Context& ctx, const YAML::Node& node, const std::string& path) {
  const double value = ReadNumber(ctx, node, path);
  if (value != std::floor(value))
    ctx.Fail(node, path, "expected a whole number, found " + Describe(node));
  if (std::abs(value) > std::numeric_limits<int>::max())
    ctx.Fail(node, path, "expected a whole number below 2^31, found " + Describe(node));
  return static_cast<int>(value);
}

std::uint64_t ReadSeed(const Context& ctx, const YAML::Node& node, const std::string& path) {
  const int value = ReadInt(ctx, node, path);
  if (value < 0) ctx.Fail(node, path, "a seed is a whole number >= 0, found " + Describe(node));
  return static_cast<std::uint64_t>(value);
}

std::string ReadString(const Context& ctx, const YAML::Node& node, const std::string& path) {
  if (!node.IsScalar()) ctx.Fail(node, path, "expected text, found " + Describe(node));
  return node.Scalar();
}

std::string ReadName(const Context& ctx, const YAML::Node& node, const std::string& path) {
  const std::string name = ReadString(ctx, node, path);
  if (!IsIdentifier(name))
    ctx.Fail(node, path, "expected a name (letters, digits, _), found " + Describe(node));
  return name;
}

bool ReadBool(const Context& ctx, const YAML::Node& node, const std::string& path) {
  const std::string text = ReadString(ctx, node, path);
  if (text == "true") return true;
  if (text == "false") return false;
  ctx.Fail(node, path, "expected true or false, found " + Describe(node));
}

ValueSpec ReadValue(const Context& ctx, const YAML::Node& node, const std::string& path) {
  if (!node.IsScalar())
    ctx.Fail(node, path, "expected a number or a parameter name, found " + Describe(node));
  ValueSpec value;
  value.mark = ctx.MarkOf(node);
  value.key_path = path;
  if (const auto number = ParseNumber(node.Scalar())) {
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

// ---- The schema: one table per block --------------------------------------------------------
// A block's table lists its keys in reading order, says which are required and how each value
// is read into the block's struct. The allowed keys of the strictness check are the table's
// keys, so a new key is one row. Defaults are those of the structs (model_spec.hpp and the
// options headers) and limits those of their Check(), which the tables' `finish` step calls.

template <typename T>
struct Field {
  const char* key;
  bool required;
  std::function<void(const Context& ctx, const YAML::Node& value, const std::string& path, T& out)>
      read;
  std::string json;  // the JSON Schema of the value, for editors (ModelSchemaJson)
};

template <typename V>
using Reader = V (*)(const Context& ctx, const YAML::Node& value, const std::string& path);

// JSON Schema fragments. The schema helps editors complete keys and flag typos; the loader,
// which also checks what a schema cannot say (cross-key rules, names that must exist), decides.
const std::string kNameJson = R"({"type":"string","pattern":"^[A-Za-z_][A-Za-z0-9_]*$"})";
const std::string kNumberJson = R"({"type":"number"})";
const std::string kValueJson = R"({"anyOf":[{"type":"number"},)" + kNameJson + "]}";

std::string ArrayJson(const std::string& items, int min_items, int max_items = -1) {
  return R"({"type":"array","items":)" + items + R"(,"minItems":)" + std::to_string(min_items) +
         (max_items >= 0 ? R"(,"maxItems":)" + std::to_string(max_items) : "") + "}";
}

// A mapping of named entries, each `values`.
std::string MapJson(const std::string& values) {
  return R"({"type":"object","propertyNames":{"pattern":"^[A-Za-z_][A-Za-z0-9_]*$"},)"
         R"("additionalProperties":)" +
         values + "}";
}

template <typename Enum>
std::string EnumJson() {
  std::string list;
  for (const auto& name : Names<Enum>()) list += (list.empty() ? "\"" : ",\"") + name + "\"";
  return R"({"enum":[)" + list + "]}";
}

// A block: its keys, the required ones, and no other key.
template <typename T>
std::string ObjectJson(const std::vector<Field<T>>& schema) {
  std::string properties, required;
  for (const auto& field : schema) {
    properties += (properties.empty() ? "\"" : ",\"") + std::string(field.key) + "\":" + field.json;
    if (field.required)
      required += (required.empty() ? "\"" : ",\"") + std::string(field.key) + "\"";
  }
  return R"({"type":"object","properties":{)" + properties + R"(},"required":[)" + required +
         R"(],"additionalProperties":false})";
}

// What each reader takes.
template <typename V>
std::string ReaderJson(Reader<V> reader) {
  if constexpr (std::is_same_v<V, double>) return kNumberJson;
  if constexpr (std::is_same_v<V, int>) return R"({"type":"integer"})";
  if constexpr (std::is_same_v<V, std::uint64_t>) return R"({"type":"integer","minimum":0})";
  if constexpr (std::is_same_v<V, bool>) return R"({"type":"boolean"})";
  if constexpr (std::is_same_v<V, ValueSpec>) return kValueJson;
  if constexpr (std::is_same_v<V, std::string>)
    return reader == static_cast<Reader<std::string>>(&ReadName) ? kNameJson
                                                                 : R"({"type":"string"})";
}

// A key read by `reader` straight into a member of the block's struct, or into a member of one
// of its members (study.pareto.population → StudySpec::Pareto::options.population).
template <typename T, typename V>
Field<T> Member(const char* key, bool required, Reader<V> reader, V T::*member) {
  return {key, required,
          [reader, member](const Context& ctx, const YAML::Node& v, const std::string& path,
                           T& out) { out.*member = reader(ctx, v, path); },
          ReaderJson(reader)};
}
template <typename T, typename O, typename V>
Field<T> Member(const char* key, bool required, Reader<V> reader, O T::*outer, V O::*inner) {
  return {key, required,
          [reader, outer, inner](const Context& ctx, const YAML::Node& v, const std::string& path,
                                 T& out) { (out.*outer).*inner = reader(ctx, v, path); },
          ReaderJson(reader)};
}

// Cross-key rules and the struct's own Check(), after every key is read.
template <typename T>
using Finish = void (*)(const Context& ctx, const YAML::Node& block, const std::string& path,
                        T& out);

template <typename T>
void ReadBlock(const Context& ctx, const YAML::Node& node, const std::string& path,
               const std::vector<Field<T>>& schema, T& out, Finish<T> finish = nullptr) {
  std::vector<std::string> keys;
  for (const auto& field : schema) keys.push_back(field.key);
  const MapReader r(ctx, node, path, keys);
  for (const auto& field : schema) {
    if (field.required || r.Has(field.key))
      field.read(ctx, r.Required(field.key), r.PathOf(field.key), out);
  }
  if (finish) finish(ctx, node, path, out);
}

// A mapping of named entries (nodes, couplings, ...), each read by `schema`, in file order.
template <typename T>
void ReadNamedEntries(const Context& ctx, const YAML::Node& node, const std::string& path,
                      const std::vector<Field<T>>& schema, std::vector<T>& out,
                      Finish<T> finish = nullptr) {
  ForEachNamed(ctx, node, path,
               [&](const std::string& name, const YAML::Node& key, const YAML::Node& entry,
                   const std::string& entry_path) {
                 T item;
                 item.name = name;
                 item.mark = ctx.MarkOf(key);
                 ReadBlock(ctx, entry, entry_path, schema, item, finish);
                 out.push_back(std::move(item));
               });
}

// A key whose value is a block of its own, read by `schema` into a member.
template <typename T, typename B>
Field<T> Block(const char* key, bool required, const std::vector<Field<B>>& schema, B T::*member,
               Finish<B> finish = nullptr) {
  return {
      key, required,
      [&schema, member, finish](const Context& ctx, const YAML::Node& v, const std::string& path,
                                T& out) { ReadBlock(ctx, v, path, schema, out.*member, finish); },
      ObjectJson(schema)};
}

// A key whose value is a mapping of named entries, each read by `schema`.
template <typename T, typename E>
Field<T> Entries(const char* key, bool required, const std::vector<Field<E>>& schema,
                 std::vector<E> T::*member, Finish<E> finish = nullptr) {
  return {key, required,
          [&schema, member, finish](const Context& ctx, const YAML::Node& v,
                                    const std::string& path, T& out) {
            ReadNamedEntries(ctx, v, path, schema, out.*member, finish);
          },
          MapJson(ObjectJson(schema))};
}

// A violated constraint of an options struct, reported at its key (or at the block when the
// key is absent and the default is what violates it).
void FailIf(const Context& ctx, const YAML::Node& block, const std::string& path,
            const std::optional<Violation>& violation) {
  if (!violation) return;
  const YAML::Node key = block[violation->field];
  throw ViolationError(*violation, ctx.MarkOf(key ? key : block), Join(path, violation->field));
}

// A list of names.
std::vector<std::string> ReadNames(const Context& ctx, const YAML::Node& list,
                                   const std::string& path, std::size_t min_size,
                                   std::vector<SourceMark>* marks = nullptr) {
  if (!list.IsSequence() || list.size() < min_size)
    ctx.Fail(list, path,
             "expected a list of " + std::string(min_size > 1 ? "at least two " : "") +
                 "names, found " + Describe(list));
  std::vector<std::string> names;
  for (std::size_t i = 0; i < list.size(); ++i) {
    names.push_back(ReadName(ctx, list[i], path));
    if (marks) marks->push_back(ctx.MarkOf(list[i]));
  }
  return names;
}

const std::vector<Field<DesignParameterSpec>> kDesignSchema = {
    Member("nominal", true, ReadNumber, &DesignParameterSpec::nominal),
    {"bounds", true,
     [](const Context& ctx, const YAML::Node& v, const std::string& path, DesignParameterSpec& d) {
       if (!v.IsSequence() || v.size() != 2)
         ctx.Fail(v, path, "expected [lower, upper], found " + Describe(v));
       d.lower = ReadNumber(ctx, v[0], path);
       d.upper = ReadNumber(ctx, v[1], path);
       if (d.lower > d.upper) ctx.Fail(v, path, "lower bound exceeds upper bound");
     },
     ArrayJson(kNumberJson, 2, 2)},
};

const std::vector<Field<NodeSpec>> kNodeSchema = {
    Member("inertia", false, ReadValue, &NodeSpec::inertia),
    {"shaft", false,
     [](const Context& ctx, const YAML::Node& v, const std::string& path, NodeSpec& n) {
       n.is_shaft = true;
       if (ReadString(ctx, v, path) != "engine")
         ctx.Fail(v, path,
                  "the only prescribed motion is 'engine' (turns at the engine's mean speed)");
     },
     R"({"enum":["engine"]})"},
};
void FinishNode(const Context& ctx, const YAML::Node& block, const std::string& path, NodeSpec&) {
  if (static_cast<bool>(block["inertia"]) == static_cast<bool>(block["shaft"]))
    ctx.Fail(block, path, "give exactly one of 'inertia' (a wheel) or 'shaft' (prescribed speed)");
}

const std::vector<Field<CouplingSpec>> kCouplingSchema = {
    {"between", true,
     [](const Context& ctx, const YAML::Node& v, const std::string& path, CouplingSpec& c) {
       if (!v.IsSequence() || v.size() != 2)
         ctx.Fail(v, path, "expected [node, node], found " + Describe(v));
       c.from = ReadName(ctx, v[0], path);
       c.to = ReadName(ctx, v[1], path);
       c.from_mark = ctx.MarkOf(v[0]);
       c.to_mark = ctx.MarkOf(v[1]);
     },
     ArrayJson(kNameJson, 2, 2)},
    Member("stiffness", true, ReadValue, &CouplingSpec::stiffness),
    Member("damping", true, ReadValue, &CouplingSpec::damping),
};

const std::vector<Field<HarmonicSpec>> kHarmonicSchema = {
    {"order", true,
     [](const Context& ctx, const YAML::Node& v, const std::string& path, HarmonicSpec& h) {
       h.order = ReadNumber(ctx, v, path);
       if (!(h.order > 0)) ctx.Fail(v, path, "must be positive");
     },
     R"({"type":"number","exclusiveMinimum":0})"},
    Member("amplitude", true, ReadValue, &HarmonicSpec::amplitude),
    Member("phase", false, ReadValue, &HarmonicSpec::phase),
};

const std::vector<Field<TorqueSpec>> kTorqueSchema = {
    {"on", true,
     [](const Context& ctx, const YAML::Node& v, const std::string& path, TorqueSpec& t) {
       t.node = ReadName(ctx, v, path);
       t.node_mark = ctx.MarkOf(v);
     },
     kNameJson},
    Member("mean", false, ReadValue, &TorqueSpec::mean),
    {"harmonics", false,
     [](const Context& ctx, const YAML::Node& v, const std::string& path, TorqueSpec& t) {
       if (!v.IsSequence()) ctx.Fail(v, path, "expected a list, found " + Describe(v));
       for (std::size_t i = 0; i < v.size(); ++i) {
         HarmonicSpec h;
         h.mark = ctx.MarkOf(v[i]);
         ReadBlock(ctx, v[i], path + "[" + std::to_string(i) + "]", kHarmonicSchema, h);
         t.harmonics.push_back(h);
       }
     },
     ArrayJson(ObjectJson(kHarmonicSchema), 0)},
};

const std::vector<Field<SpeedGrid>> kSpeedsSchema = {
    Member("from", true, ReadNumber, &SpeedGrid::from_rpm),
    Member("to", true, ReadNumber, &SpeedGrid::to_rpm),
    Member("points", true, ReadInt, &SpeedGrid::points),
};
void FinishSpeeds(const Context& ctx, const YAML::Node& block, const std::string& path,
                  SpeedGrid& grid) {
  FailIf(ctx, block, path, grid.Check());
}

const std::vector<Field<Protocol>> kProtocolSchema = {
    {"kind", true,
     [](const Context& ctx, const YAML::Node& v, const std::string& path, Protocol& p) {
       const auto kind = Parse<Protocol::Kind>(ReadString(ctx, v, path));
       if (!kind)
         ctx.Fail(v, path, "expected " + NameList<Protocol::Kind>() + ", found " + Describe(v));
       p.kind = *kind;
     },
     EnumJson<Protocol::Kind>()},
    Member("start", false, ReadNumber, &Protocol::start_s),
    Member("duration", false, ReadNumber, &Protocol::duration_s),
};
void FinishProtocol(const Context& ctx, const YAML::Node& block, const std::string& path,
                    Protocol& p) {
  if (p.kind == Protocol::Kind::kSteady && (block["duration"] || block["start"]))
    ctx.Fail(block, path, "a steady protocol takes no 'start' or 'duration'");
  if (p.kind == Protocol::Kind::kTransient && !block["duration"])
    ctx.Fail(block, path, "missing key 'duration' (the window length of a transient protocol)");
  FailIf(ctx, block, path, p.Check());
}

const std::vector<Field<ObjectiveSpec>> kObjectiveSchema = {
    {"std_of", false,
     [](const Context& ctx, const YAML::Node& v, const std::string& path, ObjectiveSpec& o) {
       o.kind = ObjectiveSpec::Kind::kStdIntegral;
       o.signal = ReadString(ctx, v, path);
       o.signal_mark = ctx.MarkOf(v);
     },
     R"({"type":"string"})"},
    {"over", false,
     [](const Context& ctx, const YAML::Node& v, const std::string& path, ObjectiveSpec&) {
       if (ReadString(ctx, v, path) != "speeds")
         ctx.Fail(v, path, "the only integration domain is 'speeds'");
     },
     R"({"enum":["speeds"]})"},
    {"sum_of", false,
     [](const Context& ctx, const YAML::Node& v, const std::string& path, ObjectiveSpec& o) {
       o.kind = ObjectiveSpec::Kind::kSum;
       o.sum_of = ReadNames(ctx, v, path, 1, &o.sum_marks);
     },
     ArrayJson(kNameJson, 1)},
    Member("divide_by", false, ReadValue, &ObjectiveSpec::divide_by),
};
void FinishObjective(const Context& ctx, const YAML::Node& block, const std::string& path,
                     ObjectiveSpec&) {
  if (static_cast<bool>(block["std_of"]) == static_cast<bool>(block["sum_of"]))
    ctx.Fail(block, path, "give exactly one of 'std_of' (a signal) or 'sum_of' (parameters)");
  if (block["std_of"] && !block["over"]) ctx.Fail(block, path, "missing key 'over'");
  if (block["sum_of"] && block["over"])
    ctx.Fail(block, Join(path, "over"), "'over' belongs to 'std_of'");
}

const std::vector<Field<StudySpec::Sensitivity>> kSensitivitySchema = {
    Member("method", false, ReadName, &StudySpec::Sensitivity::method),
    {"distribution", false,
     [](const Context& ctx, const YAML::Node& v, const std::string& path,
        StudySpec::Sensitivity& s) {
       const auto d = Parse<SensitivityOptions::Distribution>(ReadString(ctx, v, path));
       if (!d) ctx.Fail(v, path, "expected " + NameList<SensitivityOptions::Distribution>());
       s.options.distribution = *d;
     },
     EnumJson<SensitivityOptions::Distribution>()},
    Member("cov", false, ReadNumber, &StudySpec::Sensitivity::options, &SensitivityOptions::cov),
    Member("points", false, ReadInt, &StudySpec::Sensitivity::options, &SensitivityOptions::points),
    Member("samples", false, ReadInt, &StudySpec::Sensitivity::options,
           &SensitivityOptions::samples),
};
void FinishSensitivity(const Context& ctx, const YAML::Node& block, const std::string& path,
                       StudySpec::Sensitivity& s) {
  FailIf(ctx, block, path, s.options.Check());
}

const std::vector<Field<StudySpec::Pareto>> kParetoSchema = {
    Member("method", false, ReadName, &StudySpec::Pareto::method),
    {"objectives", false,
     [](const Context& ctx, const YAML::Node& v, const std::string& path, StudySpec::Pareto& p) {
       p.objectives = ReadNames(ctx, v, path, 2);
     },
     ArrayJson(kNameJson, 2)},
    Member("population", false, ReadInt, &StudySpec::Pareto::options, &ParetoOptions::population),
    Member("generations", false, ReadInt, &StudySpec::Pareto::options, &ParetoOptions::generations),
    Member("pareto_fraction", false, ReadNumber, &StudySpec::Pareto::options,
           &ParetoOptions::pareto_fraction),
    Member("elite_count", false, ReadInt, &StudySpec::Pareto::options, &ParetoOptions::elite_count),
    Member("seed", false, ReadSeed, &StudySpec::Pareto::options, &ParetoOptions::seed),
    {"reference", false,
     [](const Context& ctx, const YAML::Node& v, const std::string& path, StudySpec::Pareto& p) {
       if (!v.IsSequence() || v.size() < 2)
         ctx.Fail(v, path, "expected a list of numbers, one per objective");
       for (std::size_t i = 0; i < v.size(); ++i)
         p.options.reference.push_back(ReadNumber(ctx, v[i], path));
     },
     ArrayJson(kNumberJson, 2)},
};
void FinishPareto(const Context& ctx, const YAML::Node& block, const std::string& path,
                  StudySpec::Pareto& p) {
  p.given = true;
  FailIf(ctx, block, path, p.options.Check());
}

const std::vector<Field<StudySpec::Refine>> kRefineSchema = {
    Member("method", false, ReadName, &StudySpec::Refine::method),
    Member("enabled", false, ReadBool, &StudySpec::Refine::enabled),
};

bool IsColour(const std::string& text) {
  if (text.size() == 7 && text[0] == '#')
    return std::all_of(text.begin() + 1, text.end(),
                       [](char c) { return std::isxdigit(static_cast<unsigned char>(c)); });
  return IsIdentifier(text);
}

const std::vector<Field<StudySpec::Report>> kReportSchema = {
    {"colour", false,
     [](const Context& ctx, const YAML::Node& v, const std::string& path, StudySpec::Report& r) {
       r.colour = ReadString(ctx, v, path);
       if (!IsColour(r.colour))
         ctx.Fail(v, path,
                  "expected a colour, '#rrggbb' or a name such as black, found " + Describe(v));
     },
     R"({"type":"string","pattern":"^(#[0-9A-Fa-f]{6}|[A-Za-z_][A-Za-z0-9_]*)$"})"},
    {"baseline", false,
     [](const Context& ctx, const YAML::Node& v, const std::string& path, StudySpec::Report& r) {
       r.baseline = ReadString(ctx, v, path);
       r.baseline_mark = ctx.MarkOf(v);
       if (r.baseline.empty()) ctx.Fail(v, path, "expected a model file name");
     },
     R"({"type":"string","minLength":1})"},
};

const std::vector<Field<StudySpec>> kStudySchema = {
    Block("sensitivity", false, kSensitivitySchema, &StudySpec::sensitivity, &FinishSensitivity),
    Block("pareto", false, kParetoSchema, &StudySpec::pareto, &FinishPareto),
    Block("refine", false, kRefineSchema, &StudySpec::refine),
    Block("report", false, kReportSchema, &StudySpec::report),
};

void ReadParameters(const Context& ctx, const YAML::Node& node, const std::string& section,
                    std::vector<ParameterSpec>& out) {
  ForEachNamed(ctx, node, section,
               [&](const std::string& name, const YAML::Node& key, const YAML::Node& entry,
                   const std::string& path) {
                 out.push_back(ParameterSpec{name, ReadNumber(ctx, entry, path), ctx.MarkOf(key)});
               });
}

const std::vector<Field<ModelSpec>> kModelSchema = {
    {"format", true,
     [](const Context& ctx, const YAML::Node& v, const std::string& path, ModelSpec& m) {
       m.format = ReadInt(ctx, v, path);
       if (m.format != 1) ctx.Fail(v, path, "the only format is 1, found " + Describe(v));
     },
     R"({"const":1})"},
    Member("name", true, ReadName, &ModelSpec::name),
    Member("description", false, ReadString, &ModelSpec::description),
    {"parameters", false,
     [](const Context& ctx, const YAML::Node& v, const std::string& path, ModelSpec& m) {
       ReadParameters(ctx, v, path, m.parameters);
     },
     MapJson(kNumberJson)},
    Entries("nodes", true, kNodeSchema, &ModelSpec::nodes, &FinishNode),
    Entries("couplings", true, kCouplingSchema, &ModelSpec::couplings),
    Entries("torques", true, kTorqueSchema, &ModelSpec::torques),
    Entries("design", false, kDesignSchema, &ModelSpec::design),
    {"scenarios", false,
     [](const Context& ctx, const YAML::Node& v, const std::string& path, ModelSpec& m) {
       ForEachNamed(ctx, v, path,
                    [&](const std::string& name, const YAML::Node& key, const YAML::Node& entry,
                        const std::string& entry_path) {
                      ScenarioSpec s{name, {}, ctx.MarkOf(key)};
                      ReadParameters(ctx, entry, entry_path, s.values);
                      m.scenarios.push_back(s);
                    });
     },
     MapJson(MapJson(kNumberJson))},
    {"speeds", true,
     [](const Context& ctx, const YAML::Node& v, const std::string& path, ModelSpec& m) {
       m.speeds_mark = ctx.MarkOf(v);
       ReadBlock(ctx, v, path, kSpeedsSchema, m.speeds, &FinishSpeeds);
     },
     ObjectJson(kSpeedsSchema)},
    {"protocol", true,
     [](const Context& ctx, const YAML::Node& v, const std::string& path, ModelSpec& m) {
       m.protocol_mark = ctx.MarkOf(v);
       ReadBlock(ctx, v, path, kProtocolSchema, m.protocol, &FinishProtocol);
     },
     ObjectJson(kProtocolSchema)},
    Entries("objectives", true, kObjectiveSchema, &ModelSpec::objectives, &FinishObjective),
    {"study", false,
     [](const Context& ctx, const YAML::Node& v, const std::string& path, ModelSpec& m) {
       m.study.mark = ctx.MarkOf(v);
       ReadBlock(ctx, v, path, kStudySchema, m.study);
     },
     ObjectJson(kStudySchema)},
};

}  // namespace

ModelSpec ParseModelSpec(const std::string& text, const std::string& file_name) {
  const Context ctx(file_name);
  if (text.size() > kMaxModelFileBytes)
    throw ModelError(SourceMark{file_name, 0, 0}, "",
                     "file is larger than " + std::to_string(kMaxModelFileBytes) + " bytes");
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw ModelError(SourceMark{file_name, e.mark.line + 1, e.mark.column + 1}, "",
                     "invalid YAML: " + e.msg);
  }
  if (!root || root.IsNull()) throw ModelError(SourceMark{file_name, 1, 1}, "", "file is empty");

  ModelSpec spec;
  spec.file = file_name;
  ReadBlock(ctx, root, "", kModelSchema, spec);
  return spec;
}

ModelSpec LoadModelSpec(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec))
    throw ModelError(SourceMark{path, 0, 0}, "", "no such file (or not a regular file)");
  const auto size = std::filesystem::file_size(path, ec);
  if (!ec && size > kMaxModelFileBytes)
    throw ModelError(SourceMark{path, 0, 0}, "",
                     "file is larger than " + std::to_string(kMaxModelFileBytes) + " bytes");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ModelError(SourceMark{path, 0, 0}, "", "cannot read the file");
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw ModelError(SourceMark{path, 0, 0}, "", "cannot read the file");
  return ParseModelSpec(text.str(), path);
}

std::string ModelSchemaJson() {
  // The model block's schema with the draft and a title in front.
  return R"({"$schema":"https://json-schema.org/draft/2020-12/schema",)"
         R"("title":"libtorsion model file, format 1",)" +
         ObjectJson(kModelSchema).substr(1) + "\n";
}

std::shared_ptr<const Model> LoadModel(const std::string& path) {
  return Model::Compile(LoadModelSpec(path));
}

}  // namespace torsion
