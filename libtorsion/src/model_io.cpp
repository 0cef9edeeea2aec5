#include "torsion/model_io.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <optional>
#include <set>
#include <sstream>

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
  std::optional<YAML::Node> Optional(const std::string& key) const {
    if (!Has(key)) return std::nullopt;
    return Required(key);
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

int ReadInt(const Context& ctx, const YAML::Node& node, const std::string& path, int min,
            int max) {
  const double value = ReadNumber(ctx, node, path);
  if (value != std::floor(value))
    ctx.Fail(node, path, "expected a whole number, found " + Describe(node));
  if (value < min || value > max)
    ctx.Fail(node, path,
             "must lie in [" + std::to_string(min) + ", " + std::to_string(max) + "], found " +
                 Describe(node));
  return static_cast<int>(value);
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

void ReadDesign(const Context& ctx, const YAML::Node& node, ModelSpec& spec) {
  ForEachNamed(ctx, node, "design", [&](const std::string& name, const YAML::Node& key,
                                        const YAML::Node& entry, const std::string& path) {
    MapReader r(ctx, entry, path, {"nominal", "bounds"});
    DesignParameterSpec d;
    d.name = name;
    d.mark = ctx.MarkOf(key);
    d.nominal = ReadNumber(ctx, r.Required("nominal"), r.PathOf("nominal"));
    const YAML::Node bounds = r.Required("bounds");
    if (!bounds.IsSequence() || bounds.size() != 2)
      ctx.Fail(bounds, r.PathOf("bounds"), "expected [lower, upper], found " + Describe(bounds));
    d.lower = ReadNumber(ctx, bounds[0], r.PathOf("bounds"));
    d.upper = ReadNumber(ctx, bounds[1], r.PathOf("bounds"));
    if (d.lower > d.upper)
      ctx.Fail(bounds, r.PathOf("bounds"), "lower bound exceeds upper bound");
    spec.design.push_back(d);
  });
}

void ReadNodes(const Context& ctx, const YAML::Node& node, ModelSpec& spec) {
  ForEachNamed(ctx, node, "nodes", [&](const std::string& name, const YAML::Node& key,
                                       const YAML::Node& entry, const std::string& path) {
    MapReader r(ctx, entry, path, {"inertia", "shaft"});
    NodeSpec n;
    n.name = name;
    n.mark = ctx.MarkOf(key);
    if (r.Has("inertia") == r.Has("shaft"))
      ctx.Fail(entry, path, "give exactly one of 'inertia' (a wheel) or 'shaft' (prescribed speed)");
    if (r.Has("inertia")) {
      n.inertia = ReadValue(ctx, r.Required("inertia"), r.PathOf("inertia"));
    } else {
      n.is_shaft = true;
      const YAML::Node shaft = r.Required("shaft");
      if (ReadString(ctx, shaft, r.PathOf("shaft")) != "engine")
        ctx.Fail(shaft, r.PathOf("shaft"),
                 "the only prescribed motion is 'engine' (turns at the engine's mean speed)");
    }
    spec.nodes.push_back(n);
  });
}

void ReadCouplings(const Context& ctx, const YAML::Node& node, ModelSpec& spec) {
  ForEachNamed(ctx, node, "couplings", [&](const std::string& name, const YAML::Node& key,
                                           const YAML::Node& entry, const std::string& path) {
    MapReader r(ctx, entry, path, {"between", "stiffness", "damping"});
    CouplingSpec c;
    c.name = name;
    c.mark = ctx.MarkOf(key);
    const YAML::Node between = r.Required("between");
    if (!between.IsSequence() || between.size() != 2)
      ctx.Fail(between, r.PathOf("between"), "expected [node, node], found " + Describe(between));
    c.from = ReadName(ctx, between[0], r.PathOf("between"));
    c.to = ReadName(ctx, between[1], r.PathOf("between"));
    c.from_mark = ctx.MarkOf(between[0]);
    c.to_mark = ctx.MarkOf(between[1]);
    c.stiffness = ReadValue(ctx, r.Required("stiffness"), r.PathOf("stiffness"));
    c.damping = ReadValue(ctx, r.Required("damping"), r.PathOf("damping"));
    spec.couplings.push_back(c);
  });
}

void ReadTorques(const Context& ctx, const YAML::Node& node, ModelSpec& spec) {
  ForEachNamed(ctx, node, "torques", [&](const std::string& name, const YAML::Node& key,
                                         const YAML::Node& entry, const std::string& path) {
    MapReader r(ctx, entry, path, {"on", "mean", "harmonics"});
    TorqueSpec t;
    t.name = name;
    t.mark = ctx.MarkOf(key);
    const YAML::Node on = r.Required("on");
    t.node = ReadName(ctx, on, r.PathOf("on"));
    t.node_mark = ctx.MarkOf(on);
    t.mean = r.Has("mean") ? ReadValue(ctx, r.Required("mean"), r.PathOf("mean"))
                           : ValueSpec::Number(0.0);
    if (const auto list = r.Optional("harmonics")) {
      if (!list->IsSequence())
        ctx.Fail(*list, r.PathOf("harmonics"), "expected a list, found " + Describe(*list));
      for (std::size_t i = 0; i < list->size(); ++i) {
        const std::string hpath = r.PathOf("harmonics") + "[" + std::to_string(i) + "]";
        MapReader h(ctx, (*list)[i], hpath, {"order", "amplitude", "phase"});
        HarmonicSpec harmonic;
        harmonic.mark = ctx.MarkOf((*list)[i]);
        const YAML::Node order = h.Required("order");
        harmonic.order = ReadNumber(ctx, order, h.PathOf("order"));
        if (!(harmonic.order > 0)) ctx.Fail(order, h.PathOf("order"), "must be positive");
        harmonic.amplitude = ReadValue(ctx, h.Required("amplitude"), h.PathOf("amplitude"));
        harmonic.phase = h.Has("phase") ? ReadValue(ctx, h.Required("phase"), h.PathOf("phase"))
                                        : ValueSpec::Number(0.0);
        t.harmonics.push_back(harmonic);
      }
    }
    spec.torques.push_back(t);
  });
}

void ReadParameters(const Context& ctx, const YAML::Node& node, const std::string& section,
                    std::vector<ParameterSpec>& out) {
  ForEachNamed(ctx, node, section, [&](const std::string& name, const YAML::Node& key,
                                       const YAML::Node& entry, const std::string& path) {
    out.push_back(ParameterSpec{name, ReadNumber(ctx, entry, path), ctx.MarkOf(key)});
  });
}

void ReadScenarios(const Context& ctx, const YAML::Node& node, ModelSpec& spec) {
  ForEachNamed(ctx, node, "scenarios", [&](const std::string& name, const YAML::Node& key,
                                           const YAML::Node& entry, const std::string& path) {
    ScenarioSpec s;
    s.name = name;
    s.mark = ctx.MarkOf(key);
    ReadParameters(ctx, entry, path, s.values);
    spec.scenarios.push_back(s);
  });
}

void ReadSpeeds(const Context& ctx, const YAML::Node& node, ModelSpec& spec) {
  MapReader r(ctx, node, "speeds", {"from", "to", "points"});
  spec.speeds.mark = ctx.MarkOf(node);
  spec.speeds.from_rpm = ReadNumber(ctx, r.Required("from"), "speeds.from");
  spec.speeds.to_rpm = ReadNumber(ctx, r.Required("to"), "speeds.to");
  spec.speeds.points = ReadInt(ctx, r.Required("points"), "speeds.points", 1, 100000);
  if (!(spec.speeds.from_rpm > 0)) ctx.Fail(r.Required("from"), "speeds.from", "must be positive");
  if (spec.speeds.to_rpm < spec.speeds.from_rpm)
    ctx.Fail(r.Required("to"), "speeds.to", "must not be below speeds.from");
  if (spec.speeds.to_rpm > 1e5) ctx.Fail(r.Required("to"), "speeds.to", "must not exceed 1e5 rpm");
}

void ReadProtocol(const Context& ctx, const YAML::Node& node, ModelSpec& spec) {
  MapReader r(ctx, node, "protocol", {"kind", "start", "duration"});
  ProtocolSpec& p = spec.protocol;
  p.mark = ctx.MarkOf(node);
  const YAML::Node kind = r.Required("kind");
  const std::string text = ReadString(ctx, kind, "protocol.kind");
  if (text == "transient") {
    p.kind = ProtocolSpec::Kind::kTransient;
    const YAML::Node duration = r.Required("duration");
    p.duration_s = ReadNumber(ctx, duration, "protocol.duration");
    if (!(p.duration_s > 0) || p.duration_s > 1e5)
      ctx.Fail(duration, "protocol.duration", "must lie in (0, 1e5] s");
    if (const auto start = r.Optional("start")) {
      p.start_s = ReadNumber(ctx, *start, "protocol.start");
      if (p.start_s < 0 || p.start_s > 1e5)
        ctx.Fail(*start, "protocol.start", "must lie in [0, 1e5] s");
    }
  } else if (text == "steady") {
    p.kind = ProtocolSpec::Kind::kSteady;
    if (r.Has("duration") || r.Has("start"))
      ctx.Fail(node, "protocol", "a steady protocol takes no 'start' or 'duration'");
  } else {
    ctx.Fail(kind, "protocol.kind", "expected 'transient' or 'steady', found " + Describe(kind));
  }
}

void ReadObjectives(const Context& ctx, const YAML::Node& node, ModelSpec& spec) {
  ForEachNamed(ctx, node, "objectives", [&](const std::string& name, const YAML::Node& key,
                                            const YAML::Node& entry, const std::string& path) {
    MapReader r(ctx, entry, path, {"std_of", "over", "sum_of", "divide_by"});
    ObjectiveSpec o;
    o.name = name;
    o.mark = ctx.MarkOf(key);
    if (r.Has("std_of") == r.Has("sum_of"))
      ctx.Fail(entry, path, "give exactly one of 'std_of' (a signal) or 'sum_of' (parameters)");
    if (r.Has("std_of")) {
      o.kind = ObjectiveSpec::Kind::kStdIntegral;
      const YAML::Node signal = r.Required("std_of");
      o.signal = ReadString(ctx, signal, r.PathOf("std_of"));
      o.signal_mark = ctx.MarkOf(signal);
      const YAML::Node over = r.Required("over");
      if (ReadString(ctx, over, r.PathOf("over")) != "speeds")
        ctx.Fail(over, r.PathOf("over"), "the only integration domain is 'speeds'");
    } else {
      o.kind = ObjectiveSpec::Kind::kSum;
      if (r.Has("over")) ctx.Fail(entry, r.PathOf("over"), "'over' belongs to 'std_of'");
      const YAML::Node list = r.Required("sum_of");
      if (!list.IsSequence() || list.size() == 0)
        ctx.Fail(list, r.PathOf("sum_of"), "expected a list of parameter names");
      for (std::size_t i = 0; i < list.size(); ++i) {
        o.sum_of.push_back(ReadName(ctx, list[i], r.PathOf("sum_of")));
        o.sum_marks.push_back(ctx.MarkOf(list[i]));
      }
    }
    if (const auto divide = r.Optional("divide_by"))
      o.divide_by = ReadValue(ctx, *divide, r.PathOf("divide_by"));
    spec.objectives.push_back(o);
  });
}

void ReadStudy(const Context& ctx, const YAML::Node& node, ModelSpec& spec) {
  MapReader r(ctx, node, "study", {"sensitivity", "pareto", "refine"});
  StudySpec& s = spec.study;
  s.mark = ctx.MarkOf(node);
  if (const auto n = r.Optional("sensitivity")) {
    MapReader m(ctx, *n, "study.sensitivity",
                {"method", "distribution", "cov", "points", "samples"});
    if (const auto v = m.Optional("method")) s.sensitivity.method = ReadName(ctx, *v, m.PathOf("method"));
    if (const auto v = m.Optional("distribution")) {
      s.sensitivity.distribution = ReadString(ctx, *v, m.PathOf("distribution"));
      if (s.sensitivity.distribution != "normal" && s.sensitivity.distribution != "uniform")
        ctx.Fail(*v, m.PathOf("distribution"), "expected 'normal' or 'uniform'");
    }
    if (const auto v = m.Optional("cov")) {
      s.sensitivity.cov = ReadNumber(ctx, *v, m.PathOf("cov"));
      if (!(s.sensitivity.cov > 0) || s.sensitivity.cov >= 1)
        ctx.Fail(*v, m.PathOf("cov"), "must lie in (0, 1)");
    }
    if (const auto v = m.Optional("points")) s.sensitivity.points = ReadInt(ctx, *v, m.PathOf("points"), 1, 64);
    if (const auto v = m.Optional("samples")) s.sensitivity.samples = ReadInt(ctx, *v, m.PathOf("samples"), 16, 1 << 22);
  }
  if (const auto n = r.Optional("pareto")) {
    MapReader m(ctx, *n, "study.pareto",
                {"method", "objectives", "population", "generations", "pareto_fraction",
                 "elite_count", "seed", "reference"});
    auto& p = s.pareto;
    p.given = true;
    if (const auto v = m.Optional("method")) p.method = ReadName(ctx, *v, m.PathOf("method"));
    if (const auto v = m.Optional("objectives")) {
      if (!v->IsSequence() || v->size() < 2)
        ctx.Fail(*v, m.PathOf("objectives"), "expected a list of at least two objective names");
      p.objectives.clear();
      for (std::size_t i = 0; i < v->size(); ++i)
        p.objectives.push_back(ReadName(ctx, (*v)[i], m.PathOf("objectives")));
    }
    if (const auto v = m.Optional("population")) p.population = ReadInt(ctx, *v, m.PathOf("population"), 4, 100000);
    if (const auto v = m.Optional("generations")) p.generations = ReadInt(ctx, *v, m.PathOf("generations"), 1, 1000000);
    if (const auto v = m.Optional("pareto_fraction")) {
      p.pareto_fraction = ReadNumber(ctx, *v, m.PathOf("pareto_fraction"));
      if (!(p.pareto_fraction > 0) || p.pareto_fraction > 1)
        ctx.Fail(*v, m.PathOf("pareto_fraction"), "must lie in (0, 1]");
    }
    if (const auto v = m.Optional("elite_count")) p.elite_count = ReadInt(ctx, *v, m.PathOf("elite_count"), 0, 100000);
    if (const auto v = m.Optional("reference")) {
      if (!v->IsSequence() || v->size() < 2)
        ctx.Fail(*v, m.PathOf("reference"), "expected a list of numbers, one per objective");
      for (std::size_t i = 0; i < v->size(); ++i)
        p.reference.push_back(ReadNumber(ctx, (*v)[i], m.PathOf("reference")));
    }
    if (const auto v = m.Optional("seed")) p.seed = static_cast<std::uint64_t>(ReadInt(ctx, *v, m.PathOf("seed"), 0, 2147483647));
  }
  if (const auto n = r.Optional("refine")) {
    MapReader m(ctx, *n, "study.refine", {"method", "enabled"});
    if (const auto v = m.Optional("method")) s.refine.method = ReadName(ctx, *v, m.PathOf("method"));
    if (const auto v = m.Optional("enabled")) s.refine.enabled = ReadBool(ctx, *v, m.PathOf("enabled"));
  }
}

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
  MapReader r(ctx, root, "",
              {"format", "name", "description", "parameters", "nodes", "couplings", "torques",
               "design", "scenarios", "speeds", "protocol", "objectives", "study"});
  spec.format = ReadInt(ctx, r.Required("format"), "format", 1, 1);
  spec.name = ReadName(ctx, r.Required("name"), "name");
  if (const auto d = r.Optional("description")) spec.description = ReadString(ctx, *d, "description");
  if (const auto p = r.Optional("parameters")) ReadParameters(ctx, *p, "parameters", spec.parameters);
  ReadNodes(ctx, r.Required("nodes"), spec);
  ReadCouplings(ctx, r.Required("couplings"), spec);
  ReadTorques(ctx, r.Required("torques"), spec);
  if (const auto d = r.Optional("design")) ReadDesign(ctx, *d, spec);
  if (const auto s = r.Optional("scenarios")) ReadScenarios(ctx, *s, spec);
  ReadSpeeds(ctx, r.Required("speeds"), spec);
  ReadProtocol(ctx, r.Required("protocol"), spec);
  ReadObjectives(ctx, r.Required("objectives"), spec);
  if (const auto s = r.Optional("study")) ReadStudy(ctx, *s, spec);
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

}  // namespace torsion
