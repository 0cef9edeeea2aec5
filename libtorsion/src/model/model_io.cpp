#include "torsion/model_io.hpp"

#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>

#include "model/key_table.hpp"
#include "model/yaml_reading.hpp"
#include "torsion/enum_names.hpp"

namespace torsion {
namespace {

using namespace internal;

// ---- The model format: one key table per block ------------------------------------------------
// A block's table lists its keys in reading order, says which are required and how each value
// is read into the block's struct (key_table.hpp). Defaults are those of the structs
// (model_spec.hpp and the options headers) and limits those of their Check(), which a table's
// `finish` step calls.
const std::vector<Field<DesignParameterSpec>> kDesignSchema = {
    Member("nominal", true, ReadNumber, &DesignParameterSpec::nominal,
           "the design's value where a study starts and a single evaluation is made; outside the "
           "bounds: a warning"),
    {"bounds", true,
     [](const Context& ctx, const YAML::Node& v, const std::string& path, DesignParameterSpec& d) {
       if (!v.IsSequence() || v.size() != 2)
         ctx.Fail(v, path, "expected [lower, upper], found " + Describe(v));
       d.lower = ReadNumber(ctx, v[0], path);
       d.upper = ReadNumber(ctx, v[1], path);
       if (d.lower > d.upper) ctx.Fail(v, path, "lower bound exceeds upper bound");
     },
     ArrayJson(kNumberJson, 2, 2),
     "[lower, upper]: the interval searched by optimizers and sampled by sensitivity methods"},
};

const std::vector<Field<NodeSpec>> kNodeSchema = {
    Member("inertia", false, ReadValue, &NodeSpec::inertia,
           "a wheel's inertia [kg·m²]; a literal 0 is a massless node, condensed out statically "
           "(its couplings linear springs without damping, no torque on it); give this or shaft"),
    {"shaft", false,
     [](const Context& ctx, const YAML::Node& v, const std::string& path, NodeSpec& n) {
       n.is_shaft = true;
       if (ReadString(ctx, v, path) != "engine")
         ctx.Fail(v, path,
                  "the only prescribed motion is 'engine' (turns at the engine's mean speed)");
     },
     R"({"enum":["engine"]})",
     "prescribed motion: 'engine' turns at the engine's mean speed, the ground of the rotating "
     "frame; give this or inertia"},
};
void FinishNode(const Context& ctx, const YAML::Node& block, const std::string& path, NodeSpec&) {
  if (static_cast<bool>(block["inertia"]) == static_cast<bool>(block["shaft"]))
    ctx.Fail(block, path, "give exactly one of 'inertia' (a wheel) or 'shaft' (prescribed speed)");
}

// A list of numbers or parameter names, each with its own location.
std::vector<ValueSpec> ReadValues(const Context& ctx, const YAML::Node& v,
                                  const std::string& path) {
  if (!v.IsSequence() || v.size() == 0)
    ctx.Fail(v, path, "expected a list of numbers or parameter names, found " + Describe(v));
  std::vector<ValueSpec> values;
  for (std::size_t i = 0; i < v.size(); ++i)
    values.push_back(ReadValue(ctx, v[i], path + "[" + std::to_string(i) + "]"));
  return values;
}
const std::string kValuesJson = ArrayJson(kValueJson, 1);

const std::vector<Field<StagesSpec>> kStagesSchema = {
    {"breaks", true,
     [](const Context& ctx, const YAML::Node& v, const std::string& path, StagesSpec& s) {
       s.breaks = ReadValues(ctx, v, path);
     },
     kValuesJson, "the coast side's break twists, positive and increasing [rad]"},
    {"stiffness", true,
     [](const Context& ctx, const YAML::Node& v, const std::string& path, StagesSpec& s) {
       s.stiffness = ReadValues(ctx, v, path);
     },
     kValuesJson, "the coast side's slopes, one more than breaks [N·m/rad]"},
};
void FinishStages(const Context& ctx, const YAML::Node& block, const std::string& path,
                  StagesSpec& s) {
  if (s.stiffness.size() != s.breaks.size() + 1)
    ctx.Fail(block["stiffness"], Join(path, "stiffness"),
             "expected " + std::to_string(s.breaks.size() + 1) +
                 " stiffnesses (one more than breaks), found " +
                 std::to_string(s.stiffness.size()));
}

// `spring:` takes the drive side's stages and, optionally, `coast:` with stages of its own.
const std::vector<Field<CouplingSpec>> kSpringSchema = {
    {"breaks", true,
     [](const Context& ctx, const YAML::Node& v, const std::string& path, CouplingSpec& c) {
       c.spring.breaks = ReadValues(ctx, v, path);
     },
     kValuesJson,
     "twists x_1 < x_2 < … where the slope changes, positive [rad]; the characteristic is "
     "continuous and odd unless coast is given"},
    {"stiffness", true,
     [](const Context& ctx, const YAML::Node& v, const std::string& path, CouplingSpec& c) {
       c.spring.stiffness = ReadValues(ctx, v, path);
     },
     kValuesJson, "slopes k_1 (|x| <= x_1), k_2 (up to x_2), …: one more than breaks [N·m/rad]"},
    {"coast", false,
     [](const Context& ctx, const YAML::Node& v, const std::string& path, CouplingSpec& c) {
       c.has_coast = true;
       c.coast.mark = ctx.MarkOf(v);
       ReadBlock(ctx, v, path, kStagesSchema, c.coast, FinishStages);
     },
     ObjectJson(kStagesSchema),
     "a characteristic of its own for x < 0 (coast), as breaks and stiffness; default: the "
     "drive side mirrored"},
};
void FinishSpring(const Context& ctx, const YAML::Node& block, const std::string& path,
                  CouplingSpec& c) {
  c.staged = true;
  c.spring.mark = ctx.MarkOf(block);
  FinishStages(ctx, block, path, c.spring);
}

// A friction law's table: `law`, then the law's values in its order (friction_law.hpp).
std::vector<Field<FrictionSpec>> FrictionSchema(const FrictionLaw& law) {
  std::vector<Field<FrictionSpec>> schema = {
      {"law", true, [](const Context&, const YAML::Node&, const std::string&, FrictionSpec&) {},
       std::string(R"({"const":")") + law.name + R"("})",  // read before the table is chosen
       law.doc}};
  for (std::size_t i = 0; i < law.values.size(); ++i)
    schema.push_back(
        {law.values[i].key, law.values[i].absent_as < 0,
         [i](const Context& ctx, const YAML::Node& v, const std::string& path, FrictionSpec& f) {
           f.values[i] = ReadValue(ctx, v, path);
           f.given[i] = true;
         },
         kValueJson,
         law.values[i].Doc() +
             (law.values[i].absent_as >= 0
                  ? std::string("; default: ") + law.values[law.values[i].absent_as].key
                  : std::string())});
  return schema;
}

// The schema of `friction:`: one of the laws' blocks.
std::string FrictionJson() {
  std::string laws;
  for (const FrictionLaw* law : FrictionLaws()) {
    const std::string block = ObjectJson(FrictionSchema(*law));
    if (!laws.empty()) laws += ",";
    laws += R"({"description":)" + JsonText(law->doc) + "," + block.substr(1);
  }
  return R"({"oneOf":[)" + laws + "]}";
}

void ReadFriction(const Context& ctx, const YAML::Node& v, const std::string& path,
                  CouplingSpec& c) {
  if (!v.IsMap()) ctx.Fail(v, path, "expected a mapping with 'law', found " + Describe(v));
  const YAML::Node law_node = v["law"];
  if (!law_node) ctx.Fail(v, path, "missing key 'law' (" + FrictionLawNames() + ")");
  const FrictionLaw* law = FindFrictionLaw(ReadString(ctx, law_node, Join(path, "law")));
  if (!law)
    ctx.Fail(law_node, Join(path, "law"),
             "expected " + FrictionLawNames() + ", found " + Describe(law_node));
  FrictionSpec& f = c.friction;
  f.law = law;
  f.values.assign(law->values.size(), ValueSpec());
  f.given.assign(law->values.size(), false);
  f.mark = ctx.MarkOf(v);
  ReadBlock(ctx, v, path, FrictionSchema(*law), f);
}

// `between: [a, b]` of a coupling or a gear.
template <typename T>
Field<T> Between() {
  return {"between", true,
          [](const Context& ctx, const YAML::Node& v, const std::string& path, T& c) {
            if (!v.IsSequence() || v.size() != 2)
              ctx.Fail(v, path, "expected [node, node], found " + Describe(v));
            c.from = ReadName(ctx, v[0], path);
            c.to = ReadName(ctx, v[1], path);
            c.from_mark = ctx.MarkOf(v[0]);
            c.to_mark = ctx.MarkOf(v[1]);
          },
          ArrayJson(kNameJson, 2, 2),
          "[a, b]: the two nodes joined; the twist is x = θ_a − θ_b and the torque acts from a "
          "to b"};
}

const std::vector<Field<ShaftSpec>> kShaftSchema = {
    Member("length", true, ReadValue, &ShaftSpec::length, "the shaft's length [m]"),
    Member("outer_diameter", true, ReadValue, &ShaftSpec::outer_diameter, "outer diameter D [m]"),
    Member("inner_diameter", false, ReadValue, &ShaftSpec::inner_diameter,
           "inner diameter d of a hollow shaft [m]; J_p = π(D⁴ − d⁴)/32", "0"),
    Member("shear_modulus", true, ReadValue, &ShaftSpec::shear_modulus,
           "shear modulus G [Pa]: the stiffness is G·J_p/L"),
    Member("density", true, ReadValue, &ShaftSpec::density,
           "density ρ [kg/m³]: the shaft's own inertia is ρ·J_p·L"),
    {"elements", false,
     [](const Context& ctx, const YAML::Node& v, const std::string& path, ShaftSpec& s) {
       s.elements = ReadInt(ctx, v, path);
       if (s.elements < 1 || s.elements > 200)
         ctx.Fail(v, path, "a shaft has 1 to 200 elements, found " + Describe(v));
     },
     R"({"type":"integer","minimum":1,"maximum":200})",
     "finite elements; the internal nodes are NAME.1, NAME.2, … (signals of their own)", "1"},
    {"mass", false,
     [](const Context& ctx, const YAML::Node& v, const std::string& path, ShaftSpec& s) {
       const std::string kind = ReadString(ctx, v, path);
       if (kind != "consistent" && kind != "lumped")
         ctx.Fail(v, path, "expected consistent or lumped, found " + Describe(v));
       s.lumped = kind == "lumped";
     },
     R"({"enum":["consistent","lumped"]})",
     "each element's inertia: consistent, ρJ_pL_e/6·[[2,1],[1,2]]; lumped, half at each end",
     R"("consistent")"},
};

const std::vector<Field<CouplingSpec>> kCouplingSchema = {
    Between<CouplingSpec>(),
    Member("stiffness", false, ReadValue, &CouplingSpec::stiffness,
           "a linear spring K·x [N·m/rad]; a coupling has one of stiffness, spring or shaft"),
    {"spring", false,
     [](const Context& ctx, const YAML::Node& v, const std::string& path, CouplingSpec& c) {
       ReadBlock(ctx, v, path, kSpringSchema, c, FinishSpring);
     },
     ObjectJson(kSpringSchema),
     "a staged spring S(x) instead of stiffness: slopes between break twists"},
    {"shaft", false,
     [](const Context& ctx, const YAML::Node& v, const std::string& path, CouplingSpec& c) {
       c.has_shaft = true;
       c.shaft.mark = ctx.MarkOf(v);
       ReadBlock(ctx, v, path, kShaftSchema, c.shaft);
     },
     ObjectJson(kShaftSchema),
     "a uniform (hollow) shaft from its geometry instead of stiffness; linear"},
    Member("damping", false, ReadValue, &CouplingSpec::damping,
           "a viscous damper C·ẋ [N·m·s/rad]; with backlash, in contact only", "0"),
    {"backlash", false,
     [](const Context& ctx, const YAML::Node& v, const std::string& path, CouplingSpec& c) {
       c.has_backlash = true;
       c.backlash = ReadValue(ctx, v, path);
     },
     kValueJson,
     "total gap b >= 0 [rad] (Modelica's ElastoBacklash): no torque for |x| <= b/2, "
     "S(x ∓ b/2) + C·ẋ beyond",
     "0"},
    {"friction", false, ReadFriction, FrictionJson(),
     "friction in parallel with the spring and damper: one law's block"},
};
void FinishCoupling(const Context& ctx, const YAML::Node& block, const std::string& path,
                    CouplingSpec&) {
  const int given = static_cast<bool>(block["stiffness"]) + static_cast<bool>(block["spring"]) +
                    static_cast<bool>(block["shaft"]);
  if (given > 1) {
    const char* second = block["shaft"] ? "shaft" : "spring";
    ctx.Fail(block[second], Join(path, second),
             "give one of 'stiffness' (a linear spring), 'spring' (stages) or 'shaft' (geometry)");
  }
  if (given == 0)
    ctx.Fail(block, path,
             "missing key 'stiffness' (a linear spring; 'spring' gives one with stages, 'shaft' "
             "one from geometry)");
  if (block["shaft"] && (block["backlash"] || block["friction"]))
    ctx.Fail(block["shaft"], Join(path, "shaft"),
             "a shaft from geometry is linear: put backlash or friction on a coupling of its own");
}

// `damping: {modal: ζ}` or `{modal: [ζ_1, ζ_2, …]}`.
const std::vector<Field<ModalDampingSpec>> kModalDampingSchema = {
    {"modal", true,
     [](const Context& ctx, const YAML::Node& v, const std::string& path, ModalDampingSpec& d) {
       d.per_mode = v.IsSequence();
       d.ratios =
           d.per_mode ? ReadValues(ctx, v, path) : std::vector<ValueSpec>{ReadValue(ctx, v, path)};
     },
     R"({"oneOf":[)" + kValueJson + "," + kValuesJson + "]}",
     "modal damping ratio ζ of every elastic mode, or [ζ_1, ζ_2, …] lowest mode first: "
     "C = M·Φ·diag(2ζω)·Φᵀ·M from the undamped modes (of the linearized network with coupling "
     "laws), added to the dampers"},
};

const std::vector<Field<GearSpec>> kGearSchema = {
    Between<GearSpec>(),
    Member("ratio", true, ReadValue, &GearSpec::ratio,
           "i > 0: θ_a = i·θ_b, T_b = i·T_a, b turns at a's mean speed / i; a constant or a "
           "fixed parameter (scenarios select the gear)"),
    Member("reverses", false, ReadBool, &GearSpec::reverses,
           "true for a stage whose output turns against its input (θ_a = −i·θ_b)", "false"),
};

// A value that may follow the engine speed: a number, a parameter, or {table: [[rpm, v], …]}.
ValueSpec ReadSpeedValue(const Context& ctx, const YAML::Node& v, const std::string& path) {
  if (!v.IsMap()) return ReadValue(ctx, v, path);
  const MapReader r(ctx, v, path, {"table"});
  const YAML::Node rows = r.Required("table");
  const std::string rows_path = r.PathOf("table");
  if (!rows.IsSequence())
    ctx.Fail(rows, rows_path, "expected a list of rows [rpm, value], found " + Describe(rows));
  ValueSpec value;
  value.mark = ctx.MarkOf(v);
  value.key_path = path;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const std::string row_path = rows_path + "[" + std::to_string(i) + "]";
    if (!rows[i].IsSequence() || rows[i].size() != 2)
      ctx.Fail(rows[i], row_path, "expected a row [rpm, value], found " + Describe(rows[i]));
    const double rpm = ReadNumber(ctx, rows[i][0], row_path);
    if (!(rpm > 0)) ctx.Fail(rows[i][0], row_path, "the speeds of a table must be positive");
    if (i > 0 && !(rpm > value.table.rpm.back()))
      ctx.Fail(rows[i][0], row_path, "the speeds of a table must increase row by row");
    value.table.rpm.push_back(rpm);
    value.table.value.push_back(ReadNumber(ctx, rows[i][1], row_path));
  }
  if (rows.size() < 2) ctx.Fail(rows, rows_path, "a table needs at least two rows [rpm, value]");
  return value;
}
const std::string kSpeedValueJson =
    R"({"anyOf":[)" + kValueJson + R"(,{"type":"object","properties":{"table":)" +
    ArrayJson(ArrayJson(kNumberJson, 2, 2), 2) + R"(},"required":["table"],)" +
    R"("additionalProperties":false}]})";
template <typename T>
Field<T> SpeedValue(const char* key, bool required, ValueSpec T::*member, const char* doc,
                    const char* default_json = "") {
  return {key,
          required,
          [member](const Context& ctx, const YAML::Node& v, const std::string& path, T& out) {
            out.*member = ReadSpeedValue(ctx, v, path);
          },
          kSpeedValueJson,
          doc,
          default_json};
}

// `profile:` of a torque: {step: {at, value}}, {ramp: {start, end, value}} or
// {table: [[t, value], …]}, numbers in s and N·m.
struct StepSpec {
  double at = 0, value = 0;
};
struct RampSpec {
  double start = 0, end = 0, value = 0;
};
const std::vector<Field<StepSpec>> kStepSchema = {
    Member("at", true, ReadNumber, &StepSpec::at, "when the step comes, >= 0 [s]"),
    Member("value", true, ReadNumber, &StepSpec::value, "the torque from then on [N·m]"),
};
const std::vector<Field<RampSpec>> kRampSchema = {
    Member("start", true, ReadNumber, &RampSpec::start, "when the ramp starts, >= 0 [s]"),
    Member("end", true, ReadNumber, &RampSpec::end, "when it reaches its value, after start [s]"),
    Member("value", true, ReadNumber, &RampSpec::value, "the torque from end on [N·m]"),
};
const std::vector<Field<TimeProfile>> kProfileSchema = {
    {"step", false,
     [](const Context& ctx, const YAML::Node& v, const std::string& path, TimeProfile& p) {
       StepSpec step;
       ReadBlock(ctx, v, path, kStepSchema, step);
       if (!(step.at >= 0)) ctx.Fail(v["at"], Join(path, "at"), "must not be negative");
       p = TimeProfile::Step(step.at, step.value);
     },
     ObjectJson(kStepSchema), "0 before at, value from then on"},
    {"ramp", false,
     [](const Context& ctx, const YAML::Node& v, const std::string& path, TimeProfile& p) {
       RampSpec ramp;
       ReadBlock(ctx, v, path, kRampSchema, ramp);
       if (!(ramp.start >= 0)) ctx.Fail(v["start"], Join(path, "start"), "must not be negative");
       if (!(ramp.end > ramp.start))
         ctx.Fail(v["end"], Join(path, "end"), "must come after 'start' (a jump is a step)");
       p = TimeProfile::Ramp(ramp.start, ramp.end, ramp.value);
     },
     ObjectJson(kRampSchema), "0 before start, linear to value at end, value after"},
    {"table", false,
     [](const Context& ctx, const YAML::Node& v, const std::string& path, TimeProfile& p) {
       if (!v.IsSequence() || v.size() == 0)
         ctx.Fail(v, path, "expected a list of rows [time, value], found " + Describe(v));
       for (std::size_t i = 0; i < v.size(); ++i) {
         const std::string row = path + "[" + std::to_string(i) + "]";
         if (!v[i].IsSequence() || v[i].size() != 2)
           ctx.Fail(v[i], row, "expected a row [time, value], found " + Describe(v[i]));
         p.time_s.push_back(ReadNumber(ctx, v[i][0], row));
         p.value.push_back(ReadNumber(ctx, v[i][1], row));
         if (const std::string problem = p.Problem(); !problem.empty())
           ctx.Fail(v[i][0], row, problem);
       }
     },
     ArrayJson(ArrayJson(kNumberJson, 2, 2), 1),
     "rows [time s, torque N·m], times increasing: linear between rows, the end values "
     "outside"},
};
void FinishProfile(const Context& ctx, const YAML::Node& block, const std::string& path,
                   TimeProfile&) {
  if (block.size() != 1) ctx.Fail(block, path, "give one of 'step', 'ramp' or 'table'");
}

const std::vector<Field<PendulumSpec>> kPendulumSchema = {
    {"on", true,
     [](const Context& ctx, const YAML::Node& v, const std::string& path, PendulumSpec& p) {
       p.node = ReadName(ctx, v, path);
       p.node_mark = ctx.MarkOf(v);
     },
     kNameJson, "the inertia node that carries it"},
    Member("mass", true, ReadValue, &PendulumSpec::mass, "the pendulum's mass [kg]"),
    Member("radius", true, ReadValue, &PendulumSpec::radius,
           "radius R of its pivot on the node [m]"),
    Member("length", true, ReadValue, &PendulumSpec::length,
           "its swing length r [m]: tuned to the order √(R/r) of the node's speed"),
    Member("damping", false, ReadValue, &PendulumSpec::damping,
           "a viscous damper on the swing [N·m·s/rad]", "0"),
};

const std::vector<Field<HarmonicSpec>> kHarmonicSchema = {
    {"order", true,
     [](const Context& ctx, const YAML::Node& v, const std::string& path, HarmonicSpec& h) {
       h.order = ReadNumber(ctx, v, path);
       if (!(h.order > 0)) ctx.Fail(v, path, "must be positive");
     },
     R"({"type":"number","exclusiveMinimum":0})",
     "q: the harmonic's frequency is q times the engine speed"},
    SpeedValue("amplitude", true, &HarmonicSpec::amplitude,
               "amplitude [N·m]: amplitude·sin(q·ω·t + phase); a value or {table: [[rpm, N·m], "
               "…]}"),
    SpeedValue("phase", false, &HarmonicSpec::phase,
               "phase [rad]; a value or {table: [[rpm, rad], …]}", "0"),
};

const std::vector<Field<TorqueSpec>> kTorqueSchema = {
    {"on", true,
     [](const Context& ctx, const YAML::Node& v, const std::string& path, TorqueSpec& t) {
       t.node = ReadName(ctx, v, path);
       t.node_mark = ctx.MarkOf(v);
     },
     kNameJson, "the inertia node it acts on"},
    {"mean", false,
     [](const Context& ctx, const YAML::Node& v, const std::string& path, TorqueSpec& t) {
       if (v.IsScalar() && v.Scalar() == "balance") {
         t.balance = true;
         t.mean.mark = ctx.MarkOf(v);
         t.mean.key_path = path;
         return;
       }
       t.mean = ReadSpeedValue(ctx, v, path);
     },
     R"({"anyOf":[)" + kSpeedValueJson + R"(,{"const":"balance"}]})",
     "mean torque [N·m]; a value, {table: [[rpm, N·m], …]}, or balance: the mean that balances "
     "the free part of the network it acts on, exactly (a road load that takes the engine's "
     "mean torque through every gear)",
     "0"},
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
     ArrayJson(ObjectJson(kHarmonicSchema), 0),
     "the periodic part: a list of {order, amplitude, phase}", "[]"},
    {"profile", false,
     [](const Context& ctx, const YAML::Node& v, const std::string& path, TorqueSpec& t) {
       t.profile_mark = ctx.MarkOf(v);
       ReadBlock(ctx, v, path, kProfileSchema, t.profile, FinishProfile);
     },
     ObjectJson(kProfileSchema),  // (exactly one key: the loader's FinishProfile)
     "a torque over time, added in time histories and run-ups only: one of step, ramp, table"},
};

// ---- engines ---------------------------------------------------------------------------------

// A list of numbers, each read by ReadNumber.
std::vector<double> ReadNumbers(const Context& ctx, const YAML::Node& v, const std::string& path,
                                std::size_t min_items) {
  if (!v.IsSequence() || v.size() < min_items)
    ctx.Fail(v, path,
             "expected a list of at least " + std::to_string(min_items) + " numbers, found " +
                 Describe(v));
  std::vector<double> out;
  for (std::size_t i = 0; i < v.size(); ++i)
    out.push_back(ReadNumber(ctx, v[i], path + "[" + std::to_string(i) + "]"));
  return out;
}

const std::vector<Field<EngineSpec>> kPressureSchema = {
    {"table", true,
     [](const Context& ctx, const YAML::Node& v, const std::string& path, EngineSpec& e) {
       if (!v.IsSequence() || v.size() < 2)
         ctx.Fail(v, path,
                  "expected a list of rows [crank_deg, bar] over one cycle, found " + Describe(v));
       for (std::size_t i = 0; i < v.size(); ++i) {
         const std::string row = path + "[" + std::to_string(i) + "]";
         if (!v[i].IsSequence() || v[i].size() != 2)
           ctx.Fail(v[i], row, "expected a row [crank_deg, bar], found " + Describe(v[i]));
         const double angle = ReadNumber(ctx, v[i][0], row);
         if (i == 0 && angle != 0)
           ctx.Fail(v[i][0], row, "the table starts at firing TDC, 0°: found " + Describe(v[i][0]));
         if (i > 0 && !(angle > e.pressure_degrees.back()))
           ctx.Fail(v[i][0], row,
                    "crank angles must increase: " + Describe(v[i][0]) + " follows " +
                        ShortestText(e.pressure_degrees.back()));
         e.pressure_degrees.push_back(angle);
         e.pressure_bar.push_back(ReadNumber(ctx, v[i][1], row));
         if (e.pressure_bar.back() < 0)
           ctx.Fail(v[i][1], row,
                    "an absolute cylinder pressure cannot be negative: found " + Describe(v[i][1]) +
                        " bar");
       }
     },
     ArrayJson(ArrayJson(kNumberJson, 2, 2), 2),
     "rows [crank angle °, cylinder pressure bar] from firing TDC, 0°, to the cycle's end "
     "(720° or 360°), angles increasing: linear between rows"},
};

const std::vector<Field<EngineSpec>> kTangentialSchema = {
    {"orders", true,
     [](const Context& ctx, const YAML::Node& v, const std::string& path, EngineSpec& e) {
       e.tangential_orders = ReadNumbers(ctx, v, path, 1);
       for (std::size_t i = 0; i < e.tangential_orders.size(); ++i)
         if (!(e.tangential_orders[i] > 0))
           ctx.Fail(v[i], path + "[" + std::to_string(i) + "]",
                    "an order is positive, found " + Describe(v[i]));
     },
     ArrayJson(R"({"type":"number","exclusiveMinimum":0})", 1),
     "the orders q of the harmonics: 0.5, 1, 1.5, … (4-stroke) or 1, 2, … (2-stroke)"},
    {"coefficients", true,
     [](const Context& ctx, const YAML::Node& v, const std::string& path, EngineSpec& e) {
       if (!v.IsSequence())
         ctx.Fail(v, path, "expected a list of [sin, cos], found " + Describe(v));
       for (std::size_t i = 0; i < v.size(); ++i) {
         const std::string row = path + "[" + std::to_string(i) + "]";
         const std::vector<double> pair = ReadNumbers(ctx, v[i], row, 2);
         if (pair.size() != 2)
           ctx.Fail(v[i], row, "expected [sin, cos] [bar], found " + Describe(v[i]));
         e.tangential_coefficients.push_back({pair[0], pair[1]});
       }
     },
     ArrayJson(ArrayJson(kNumberJson, 2, 2), 1),
     "[sin, cos] per order [bar]: tangential pressure p_t = Σ sin·sin(qθ) + cos·cos(qθ), "
     "torque p_t·A·r"},
};

const std::vector<Field<EngineSpec>> kEngineSchema = {
    {"throws", true,
     [](const Context& ctx, const YAML::Node& v, const std::string& path, EngineSpec& e) {
       e.throws_mark = ctx.MarkOf(v);
       if (!v.IsSequence() || v.size() == 0)
         ctx.Fail(v, path,
                  "expected a list of nodes (the throws in cylinder order), found " + Describe(v));
       for (std::size_t i = 0; i < v.size(); ++i) {
         e.throws.push_back(ReadName(ctx, v[i], path + "[" + std::to_string(i) + "]"));
         e.throw_marks.push_back(ctx.MarkOf(v[i]));
       }
     },
     ArrayJson(kNameJson, 1),
     "the inertia nodes of the throws in cylinder order, or one node for a rigid crank"},
    {"firing_order", true,
     [](const Context& ctx, const YAML::Node& v, const std::string& path, EngineSpec& e) {
       e.firing_order_mark = ctx.MarkOf(v);
       if (!v.IsSequence() || v.size() == 0)
         ctx.Fail(v, path,
                  "expected the cylinders' numbers in firing sequence, found " + Describe(v));
       for (std::size_t i = 0; i < v.size(); ++i)
         e.firing_order.push_back(ReadInt(ctx, v[i], path + "[" + std::to_string(i) + "]"));
       std::vector<int> sorted = e.firing_order;
       std::sort(sorted.begin(), sorted.end());
       for (std::size_t i = 0; i < sorted.size(); ++i)
         if (sorted[i] != static_cast<int>(i) + 1)
           ctx.Fail(v, path,
                    "the firing order must name each of the cylinders 1 … " +
                        std::to_string(sorted.size()) + " once, found " + Describe(v));
     },
     ArrayJson(R"({"type":"integer","minimum":1})", 1),
     "the cylinders' numbers (1 … n) in firing sequence; its length is the cylinder count"},
    {"firing_angles", false,
     [](const Context& ctx, const YAML::Node& v, const std::string& path, EngineSpec& e) {
       e.firing_angles_mark = ctx.MarkOf(v);
       e.firing_angles = ReadNumbers(ctx, v, path, 1);
     },
     ArrayJson(kNumberJson, 1),
     "each cylinder's firing angle in cylinder order, 0 <= ψ < the cycle [°]; default: even "
     "firing in the firing order"},
    Member("cycle", false, ReadOption<EngineCycle>, &EngineSpec::cycle,
           "4stroke: a 720° cycle, orders 0.5, 1, …; 2stroke: 360°, orders 1, 2, …",
           R"("4stroke")"),
    Member("bore", true, ReadValue, &EngineSpec::bore, "cylinder bore [m]"),
    Member("stroke", true, ReadValue, &EngineSpec::stroke,
           "piston stroke, twice the crank radius [m]"),
    Member("conrod", true, ReadValue, &EngineSpec::conrod,
           "connecting-rod length, longer than the crank radius [m]"),
    Member("reciprocating_mass", false, ReadValue, &EngineSpec::reciprocating_mass,
           "oscillating mass per cylinder [kg]: its torque ∝ ω²; m·r²/2 is added to the throw",
           "0"),
    Member("load", false, ReadValue, &EngineSpec::load,
           "a factor on the pressure (or the tangential coefficients)", "1"),
    {"max_order", false,
     [](const Context& ctx, const YAML::Node& v, const std::string& path, EngineSpec& e) {
       e.max_order = ReadNumber(ctx, v, path);
       if (!(e.max_order >= 0.5 && e.max_order <= 100))
         ctx.Fail(v, path, "the highest order is 0.5 … 100, found " + Describe(v));
     },
     R"({"type":"number","minimum":0.5,"maximum":100})",
     "the highest order of a pressure trace's harmonics kept", "12"},
    {"pressure", false,
     [](const Context& ctx, const YAML::Node& v, const std::string& path, EngineSpec& e) {
       e.source_mark = ctx.MarkOf(v);
       ReadBlock(ctx, v, path, kPressureSchema, e);
     },
     ObjectJson(kPressureSchema), "the cylinder pressure over one cycle; give this or tangential"},
    {"tangential", false,
     [](const Context& ctx, const YAML::Node& v, const std::string& path, EngineSpec& e) {
       e.source_mark = ctx.MarkOf(v);
       ReadBlock(ctx, v, path, kTangentialSchema, e);
       if (e.tangential_coefficients.size() != e.tangential_orders.size())
         ctx.Fail(v, path,
                  std::to_string(e.tangential_orders.size()) + " orders and " +
                      std::to_string(e.tangential_coefficients.size()) +
                      " coefficient rows: give one [sin, cos] per order");
     },
     ObjectJson(kTangentialSchema),
     "the tangential-pressure harmonics of one cylinder instead of a pressure trace"},
};

void FinishEngine(const Context& ctx, const YAML::Node& block, const std::string& path,
                  EngineSpec& e) {
  if (block["pressure"] && block["tangential"])
    ctx.Fail(block["tangential"], Join(path, "tangential"),
             "give the pressure trace or the tangential harmonics, not both");
  if (!block["pressure"] && !block["tangential"])
    ctx.Fail(block, path,
             "missing key 'pressure' ({table: [[crank_deg, bar], …]}) or "
             "'tangential' ({orders, coefficients})");
  const std::size_t cylinders = e.firing_order.size();
  if (e.throws.size() != 1 && e.throws.size() != cylinders)
    ctx.Fail(block["throws"], Join(path, "throws"),
             std::to_string(e.throws.size()) + " throws for " + std::to_string(cylinders) +
                 " cylinders in the firing order: give one node per cylinder, or one for a "
                 "rigid crank");
  if (!e.firing_angles.empty() && e.firing_angles.size() != cylinders)
    ctx.Fail(block["firing_angles"], Join(path, "firing_angles"),
             std::to_string(e.firing_angles.size()) + " firing angles for " +
                 std::to_string(cylinders) + " cylinders: one per cylinder, in cylinder order");
  // The cycle's order step (0.5 or 1, its first order) and its length in crank degrees.
  const double step = CycleOrders(e.cycle, 1.0).front();
  const double cycle_degrees = 360.0 / step;
  for (std::size_t i = 0; i < e.firing_angles.size(); ++i)
    if (!(e.firing_angles[i] >= 0 && e.firing_angles[i] < cycle_degrees))
      ctx.Fail(block["firing_angles"][i],
               Join(path, "firing_angles") + "[" + std::to_string(i) + "]",
               "a firing angle is 0 ≤ ψ < " + ShortestText(cycle_degrees) +
                   "° (the cycle), found " + ShortestText(e.firing_angles[i]));
  if (block["pressure"] && e.pressure_degrees.back() != cycle_degrees) {
    const YAML::Node table = block["pressure"]["table"];
    ctx.Fail(table[table.size() - 1][0], Join(path, "pressure.table"),
             std::string("the table must span one ") + ToString(e.cycle) + " cycle, 0 … " +
                 ShortestText(cycle_degrees) + "°: it ends at " +
                 ShortestText(e.pressure_degrees.back()) + "°");
  }
  for (std::size_t i = 0; i < e.tangential_orders.size(); ++i) {
    const double q = e.tangential_orders[i];
    if (std::abs(q / step - std::round(q / step)) > 1e-9)
      ctx.Fail(block["tangential"]["orders"][i],
               Join(path, "tangential.orders") + "[" + std::to_string(i) + "]",
               std::string("a ") + ToString(e.cycle) + " cycle has the orders " +
                   (step == 0.5 ? "0.5, 1, 1.5, …" : "1, 2, 3, …") + ", found " + ShortestText(q));
  }
  // Literal lengths here, at their place (each one's sign: the compiler; parameters: when
  // their values are known, Model::LawViolation).
  if (e.stroke.parameter.empty() && e.conrod.parameter.empty() && e.stroke.number > 0 &&
      !(e.conrod.number > 0.5 * e.stroke.number))
    ctx.Fail(block["conrod"], Join(path, "conrod"),
             CrankTrain{1.0, e.stroke.number, e.conrod.number}.Problem());
}

const std::vector<Field<SpeedGrid>> kSpeedsSchema = OwnRows<SpeedGrid>();
void FinishSpeeds(const Context& ctx, const YAML::Node& block, const std::string& path,
                  SpeedGrid& grid) {
  FailIf(ctx, block, path, grid.Check());
}

const std::vector<Field<Protocol>> kProtocolSchema = OwnRows<Protocol>();
void FinishProtocol(const Context& ctx, const YAML::Node& block, const std::string& path,
                    Protocol& p) {
  if (p.kind == Protocol::Kind::kSteady && (block["duration"] || block["start"]))
    ctx.Fail(block, path, "a steady protocol takes no 'start' or 'duration'");
  if (p.kind == Protocol::Kind::kTransient && !block["duration"])
    ctx.Fail(block, path, "missing key 'duration' (the window length of a transient protocol)");
  FailIf(ctx, block, path, p.Check());
}

// An objective: one key per kind (objective_kind.hpp), `over` for a kind on a signal, the divisor.
std::vector<Field<ObjectiveSpec>> ObjectiveRows() {
  std::vector<Field<ObjectiveSpec>> rows;
  for (const ObjectiveKind* kind : ObjectiveKinds()) {
    if (kind->on_signal())
      rows.push_back({kind->key(), false,
                      [kind](const Context& ctx, const YAML::Node& v, const std::string& path,
                             ObjectiveSpec& o) {
                        o.kind = kind;
                        o.signal = ReadString(ctx, v, path);
                        o.signal_mark = ctx.MarkOf(v);
                      },
                      R"({"type":"string"})",
                      std::string("the objective is ") + kind->what() +
                          ": COUPLING.torque, NODE.angle or NODE.speed"});
    else
      rows.push_back({kind->key(), false,
                      [kind](const Context& ctx, const YAML::Node& v, const std::string& path,
                             ObjectiveSpec& o) {
                        o.kind = kind;
                        o.parameters = ReadNames(ctx, v, path, 1, &o.parameter_marks);
                      },
                      ArrayJson(kNameJson, 1),
                      std::string("the objective is ") + kind->what() + ": a list of them"});
  }
  rows.push_back(
      {"over", false,
       [](const Context& ctx, const YAML::Node& v, const std::string& path, ObjectiveSpec&) {
         if (ReadString(ctx, v, path) != "speeds")
           ctx.Fail(v, path, "the only integration domain is 'speeds'");
       },
       R"({"enum":["speeds"]})",
       "with a signal: integrated over the model's speeds (the trapezoidal rule over rpm)"});
  rows.push_back(Member("divide_by", false, ReadValue, &ObjectiveSpec::divide_by,
                        "a divisor of the value (a number or parameter)", "1"));
  return rows;
}
const std::vector<Field<ObjectiveSpec>> kObjectiveSchema = ObjectiveRows();
void FinishObjective(const Context& ctx, const YAML::Node& block, const std::string& path,
                     ObjectiveSpec& o) {
  int given = 0;
  std::vector<std::string> on_signal;
  for (const ObjectiveKind* kind : ObjectiveKinds()) {
    given += static_cast<bool>(block[kind->key()]);
    if (kind->on_signal()) on_signal.push_back(kind->key());
  }
  if (given != 1) ctx.Fail(block, path, "give exactly one of " + ObjectiveKindList());
  if (o.kind->on_signal() && !block["over"]) ctx.Fail(block, path, "missing key 'over'");
  if (!o.kind->on_signal() && block["over"])
    ctx.Fail(block["over"], Join(path, "over"), "'over' belongs to " + QuotedList(on_signal));
}

// `method:` of a study step: a plugin's name, kept with its place for the check against the
// program's plugins (the loader does not know them).
template <typename T>
Field<T> MethodName() {
  return {"method", false,
          [](const Context& ctx, const YAML::Node& v, const std::string& path, T& step) {
            step.method = ReadName(ctx, v, path);
            step.method_mark = ctx.MarkOf(v);
          },
          kNameJson, "the method: a plugin's name (torsion-opt --list-plugins lists them)"};
}

const std::vector<Field<StudySpec::Sensitivity>> kSensitivitySchema = Rows<StudySpec::Sensitivity>(
    {MethodName<StudySpec::Sensitivity>()}, OptionRows(&StudySpec::Sensitivity::options));
void FinishSensitivity(const Context& ctx, const YAML::Node& block, const std::string& path,
                       StudySpec::Sensitivity& s) {
  FailIf(ctx, block, path, s.options.Check());
}

const std::vector<Field<StudySpec::Pareto>> kParetoSchema = Rows<StudySpec::Pareto>(
    {
        MethodName<StudySpec::Pareto>(),
        {"objectives", false,
         [](const Context& ctx, const YAML::Node& v, const std::string& path,
            StudySpec::Pareto& p) {
           p.objective_marks.clear();
           p.objectives = ReadNames(ctx, v, path, 2, &p.objective_marks);
           for (std::size_t i = 1; i < p.objectives.size(); ++i)
             for (std::size_t j = 0; j < i; ++j)
               if (p.objectives[i] == p.objectives[j])
                 ctx.Fail(
                     v[i], path,
                     "objective '" + p.objectives[i] +
                         "' is named twice: a front of an objective against itself is one point");
         },
         ArrayJson(kNameJson, 2), "the objectives of the front, two or more, by name",
         R"(["F1","F2"])"},
        {"reference", false,
         [](const Context& ctx, const YAML::Node& v, const std::string& path,
            StudySpec::Pareto& p) {
           if (!v.IsSequence() || v.size() < 2)
             ctx.Fail(v, path, "expected a list of numbers, one per objective");
           for (std::size_t i = 0; i < v.size(); ++i)
             p.options.reference.push_back(ReadNumber(ctx, v[i], path));
         },
         ArrayJson(kNumberJson, 2),
         "the hypervolume's reference point, one number per objective; default: 1.5 × the "
         "nominal design's objectives"},
    },
    OptionRows(&StudySpec::Pareto::options));
void FinishPareto(const Context& ctx, const YAML::Node& block, const std::string& path,
                  StudySpec::Pareto& p) {
  FailIf(ctx, block, path, p.options.Check());
}

const std::vector<Field<StudySpec::Refine>> kRefineSchema =
    Rows<StudySpec::Refine>({MethodName<StudySpec::Refine>(),
                             Member("enabled", false, ReadBool, &StudySpec::Refine::enabled,
                                    "refine the front by local optimization", "true")},
                            OptionRows(&StudySpec::Refine::options));
void FinishRefine(const Context& ctx, const YAML::Node& block, const std::string& path,
                  StudySpec::Refine& r) {
  FailIf(ctx, block, path, r.options.Check());
}

const std::vector<Field<StudySpec::Fit>> kFitSchema = Rows<StudySpec::Fit>(
    {
        {"parameters", false,
         [](const Context& ctx, const YAML::Node& v, const std::string& path, StudySpec::Fit& f) {
           f.parameter_marks.clear();
           f.parameters = ReadNames(ctx, v, path, 1, &f.parameter_marks);
         },
         ArrayJson(kNameJson, 1), "the design parameters to fit (torsion-fit --fit overrides)"},
        {"data", false,
         [](const Context& ctx, const YAML::Node& v, const std::string& path, StudySpec::Fit& f) {
           if (!v.IsSequence() || v.size() == 0)
             ctx.Fail(v, path, "expected a list of data files, found " + Describe(v));
           for (std::size_t i = 0; i < v.size(); ++i) {
             f.data.push_back(ReadString(ctx, v[i], path));
             f.data_marks.push_back(ctx.MarkOf(v[i]));
             if (f.data.back().empty()) ctx.Fail(v[i], path, "expected a file name");
           }
         },
         ArrayJson(R"({"type":"string","minLength":1})", 1),
         "measured data files (order or time data), relative to the model file "
         "(torsion-fit --data overrides)"},
        {"loss", false,
         [](const Context& ctx, const YAML::Node& v, const std::string& path, StudySpec::Fit& f) {
           const std::string expected =
               "expected none, {huber: δ} or {cauchy: δ} (δ > 0, in "
               "standard deviations), found ";
           if (v.IsScalar() && v.as<std::string>() == "none") {
             f.options.loss = FitOptions::Loss::kNone;
             return;
           }
           if (!v.IsMap() || v.size() != 1) ctx.Fail(v, path, expected + Describe(v));
           const std::string kind = v.begin()->first.as<std::string>();
           const auto loss = Parse<FitOptions::Loss>(kind);
           if (!loss || *loss == FitOptions::Loss::kNone)
             ctx.Fail(v.begin()->first, path, expected + "'" + kind + "'");
           f.options.loss = *loss;
           f.options.loss_scale = ReadNumber(ctx, v.begin()->second, Join(path, kind));
           if (!(f.options.loss_scale > 0))
             ctx.Fail(v.begin()->second, Join(path, kind), "the loss's scale δ is > 0");
         },
         R"({"oneOf":[{"const":"none"},{"type":"object","properties":{"huber":{"type":"number","exclusiveMinimum":0},"cauchy":{"type":"number","exclusiveMinimum":0}},"additionalProperties":false,"minProperties":1,"maxProperties":1}]})",
         "a robust loss for outliers: none, {huber: δ} or {cauchy: δ}, δ > 0 in standard "
         "deviations",
         R"("none")"},
    },
    OptionRows(&StudySpec::Fit::options));
void FinishFit(const Context& ctx, const YAML::Node& block, const std::string& path,
               StudySpec::Fit& f) {
  FailIf(ctx, block, path, f.options.Check());
}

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
     R"({"type":"string","pattern":"^(#[0-9A-Fa-f]{6}|[A-Za-z_][A-Za-z0-9_]*)$"})",
     "the gnuplot colour of this model's curves, '#rrggbb' or a name; default: gnuplot's "
     "palette"},
    {"baseline", false,
     [](const Context& ctx, const YAML::Node& v, const std::string& path, StudySpec::Report& r) {
       r.baseline = ReadString(ctx, v, path);
       r.baseline_mark = ctx.MarkOf(v);
       if (r.baseline.empty()) ctx.Fail(v, path, "expected a model file name");
     },
     R"({"type":"string","minLength":1})",
     "a model file, relative to this one, whose nominal design torsion-opt's plots show beside "
     "the best design; default: this model's nominal design"},
};

const std::vector<Field<StudySpec>> kStudySchema = {
    Block("sensitivity", false, kSensitivitySchema, &StudySpec::sensitivity, &FinishSensitivity,
          "torsion-gsa's and torsion-opt's sensitivity analysis"),
    Block("pareto", false, kParetoSchema, &StudySpec::pareto, &FinishPareto,
          "torsion-opt's multi-objective search"),
    Block("refine", false, kRefineSchema, &StudySpec::refine, &FinishRefine,
          "torsion-opt's local refinement of the front"),
    Block("fit", false, kFitSchema, &StudySpec::fit, &FinishFit, "torsion-fit's calibration"),
    Block<StudySpec, StudySpec::Report>("report", false, kReportSchema, &StudySpec::report, nullptr,
                                        "how torsion-opt draws this model"),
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
     R"({"const":1})", "the format's version: 1"},
    Member("name", true, ReadName, &ModelSpec::name,
           "the model's name (letters, digits, _): names its results folder"),
    Member("description", false, ReadString, &ModelSpec::description,
           "free text (quote it if it holds ': ')"),
    {"parameters", false,
     [](const Context& ctx, const YAML::Node& v, const std::string& path, ModelSpec& m) {
       ReadParameters(ctx, v, path, m.parameters);
     },
     MapJson(kNumberJson),
     "NAME: number, fixed named values; any value of the model may name one (scenarios and "
     "--set override them)"},
    Entries("nodes", true, kNodeSchema, &ModelSpec::nodes, &FinishNode,
            "NAME: the network's nodes, each an inertia or a shaft"),
    Entries("couplings", true, kCouplingSchema, &ModelSpec::couplings, FinishCoupling,
            "NAME: springs, dampers and their laws between two nodes"),
    Entries<ModelSpec, GearSpec>("gears", false, kGearSchema, &ModelSpec::gears, nullptr,
                                 "NAME: rigid gear stages (Modelica's IdealGear); no loops"),
    Entries<ModelSpec, PendulumSpec>("pendulums", false, kPendulumSchema, &ModelSpec::pendulums,
                                     nullptr,
                                     "NAME: centrifugal pendulum absorbers on inertia nodes; "
                                     "signals NAME.angle and NAME.speed"),
    {"damping", false,
     [](const Context& ctx, const YAML::Node& v, const std::string& path, ModelSpec& m) {
       m.damping.given = true;
       m.damping.mark = ctx.MarkOf(v);
       ReadBlock(ctx, v, path, kModalDampingSchema, m.damping);
     },
     ObjectJson(kModalDampingSchema), "damping of the network's modes"},
    Entries<ModelSpec, TorqueSpec>("torques", false, kTorqueSchema, &ModelSpec::torques, nullptr,
                                   "NAME: torque sources, mean + Σ amplitude·sin(order·ω·t + "
                                   "phase) (+ profile)"),
    Entries("engines", false, kEngineSchema, &ModelSpec::engines, FinishEngine,
            "NAME: engines whose cylinders' gas and inertia torques drive their throws"),
    Entries<ModelSpec, DesignParameterSpec>(
        "design", false, kDesignSchema, &ModelSpec::design, nullptr,
        "NAME: design parameters, what optimizers and sensitivity methods vary"),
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
     MapJson(MapJson(kNumberJson)),
     "NAME: {PARAMETER: number, …}, named overrides of fixed parameters (--scenario)"},
    {"speeds", false,
     [](const Context& ctx, const YAML::Node& v, const std::string& path, ModelSpec& m) {
       m.speeds_mark = ctx.MarkOf(v);
       ReadBlock(ctx, v, path, kSpeedsSchema, m.speeds, &FinishSpeeds);
     },
     ObjectJson(kSpeedsSchema),
     "the engine-speed grid of sweeps and objectives (a speed is --time's or --speed's)"},
    {"protocol", false,
     [](const Context& ctx, const YAML::Node& v, const std::string& path, ModelSpec& m) {
       m.protocol_mark = ctx.MarkOf(v);
       ReadBlock(ctx, v, path, kProtocolSchema, m.protocol, &FinishProtocol);
     },
     ObjectJson(kProtocolSchema), "how a speed's response is computed: steady or transient"},
    Entries("objectives", false, kObjectiveSchema, &ModelSpec::objectives, &FinishObjective,
            "NAME: the quantities studies minimize"),
    {"study", false,
     [](const Context& ctx, const YAML::Node& v, const std::string& path, ModelSpec& m) {
       m.study.mark = ctx.MarkOf(v);
       ReadBlock(ctx, v, path, kStudySchema, m.study);
     },
     ObjectJson(kStudySchema), "the defaults of the programs' analyses"},
};

// The line and column (1-based) of the first character outside comments and blanks, if any.
std::optional<std::pair<int, int>> FirstContent(const std::string& text) {
  int line = 1, column = 1;
  bool comment = false;
  for (const char c : text) {
    if (c == '\n') {
      ++line, column = 1, comment = false;
      continue;
    }
    if (c == '#' && !comment) comment = true;
    if (!comment && !std::isspace(static_cast<unsigned char>(c))) return std::pair{line, column};
    ++column;
  }
  return std::nullopt;
}

// Where a second YAML document starts, if the text holds one. Not YAML::LoadAll: on some
// malformed text (a line starting with ',') its parser returns the same document again and
// again without advancing, and LoadAll collects them until memory runs out. Two documents at
// most are asked for here, and one that starts where the first did is that stall, not a
// second document (the first document's own checks then report the text).
std::optional<YAML::Mark> SecondDocumentStart(const std::string& text) {
  struct DocumentStart : YAML::EventHandler {
    YAML::Mark mark = YAML::Mark::null_mark();
    void OnDocumentStart(const YAML::Mark& m) override { mark = m; }
    void OnDocumentEnd() override {}
    void OnNull(const YAML::Mark&, YAML::anchor_t) override {}
    void OnAlias(const YAML::Mark&, YAML::anchor_t) override {}
    void OnScalar(const YAML::Mark&, const std::string&, YAML::anchor_t,
                  const std::string&) override {}
    void OnSequenceStart(const YAML::Mark&, const std::string&, YAML::anchor_t,
                         YAML::EmitterStyle::value) override {}
    void OnSequenceEnd() override {}
    void OnMapStart(const YAML::Mark&, const std::string&, YAML::anchor_t,
                    YAML::EmitterStyle::value) override {}
    void OnMapEnd() override {}
  };
  std::istringstream stream(text);
  YAML::Parser parser(stream);
  DocumentStart first, second;
  if (!parser.HandleNextDocument(first) || !parser.HandleNextDocument(second)) return std::nullopt;
  if (second.mark.pos <= first.mark.pos) return std::nullopt;
  return second.mark;
}

}  // namespace

ModelSpec ParseModelSpec(const std::string& text, const std::string& file_name) {
  const Context ctx(file_name);
  if (text.size() > kMaxModelFileBytes)
    throw ModelError(SourceMark{file_name, 0, 0}, "",
                     "file is larger than " + std::to_string(kMaxModelFileBytes) + " bytes");
  YAML::Node root;
  std::optional<YAML::Mark> second_document;
  try {
    root = YAML::Load(text);
    second_document = SecondDocumentStart(text);
  } catch (const YAML::Exception& e) {
    throw ModelError(SourceMark{file_name, e.mark.line + 1, e.mark.column + 1}, "",
                     "invalid YAML: " + e.msg);
  }
  // A second document would be ignored by the reader, and so by the user's next edit of it.
  if (second_document)
    throw ModelError(SourceMark{file_name, second_document->line + 1, second_document->column + 1},
                     "", "a second YAML document ('---'): a model file holds one model");
  if (!root || root.IsNull()) {
    if (const auto content = FirstContent(text))
      throw ModelError(SourceMark{file_name, content->first, content->second}, "",
                       "invalid YAML: no model can be read from here");
    throw ModelError(SourceMark{file_name, 1, 1}, "", "file is empty");
  }

  ModelSpec spec;
  spec.file = file_name;
  ReadBlock(ctx, root, "", kModelSchema, spec);
  spec.speeds_given = static_cast<bool>(root["speeds"]);
  spec.protocol_given = static_cast<bool>(root["protocol"]);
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
