// Key tables (internal to the loader): a block of a model file described once, as rows of
// key, presence, reader and JSON Schema, from which come the strictness check, the reading and
// the schema for editors.
#pragma once

#include <cmath>
#include <functional>
#include <string>
#include <type_traits>
#include <vector>

#include "torsion/enum_names.hpp"
#include "torsion/option_fields.hpp"
#include "yaml_reading.hpp"

namespace torsion::internal {

// The allowed keys of a block's strictness check are its table's keys: a new key is one row.

template <typename T>
struct Field {
  const char* key;
  bool required;
  std::function<void(const Context& ctx, const YAML::Node& value, const std::string& path, T& out)>
      read;
  std::string json;  // the JSON Schema of the value, for editors (ModelSchemaJson)
  // One line for editors and the model reference (docs/reference/model.md): what the value
  // means, in which unit ("[N·m/rad]"), and what holds when the key is left out.
  std::string doc = "";
  std::string default_json = "";  // the default as JSON ("0", "\"consistent\""); "" if none
};

template <typename V>
using Reader = V (*)(const Context& ctx, const YAML::Node& value, const std::string& path);

// JSON Schema fragments. The schema helps editors complete keys and flag typos; the loader,
// which also checks what a schema cannot say (cross-key rules, names that must exist), decides.
inline const std::string kNameJson = R"({"type":"string","pattern":"^[A-Za-z_][A-Za-z0-9_]*$"})";
inline const std::string kNumberJson = R"({"type":"number"})";
inline const std::string kValueJson = R"({"anyOf":[{"type":"number"},)" + kNameJson + "]}";

inline std::string ArrayJson(const std::string& items, int min_items, int max_items = -1) {
  return R"({"type":"array","items":)" + items + R"(,"minItems":)" + std::to_string(min_items) +
         (max_items >= 0 ? R"(,"maxItems":)" + std::to_string(max_items) : "") + "}";
}

// A mapping of named entries, each `values`.
inline std::string MapJson(const std::string& values) {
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

inline std::string JsonText(const std::string& text) {
  std::string out = "\"";
  for (char c : text) out += (c == '"' || c == '\\') ? std::string("\\") + c : std::string(1, c);
  return out + "\"";
}

// A value's schema with its doc and default in front, so an editor shows them on hover.
template <typename T>
std::string DocumentedJson(const Field<T>& field) {
  if (field.doc.empty() && field.default_json.empty()) return field.json;
  std::string front = "{";
  if (!field.doc.empty()) front += R"("description":)" + JsonText(field.doc) + ",";
  if (!field.default_json.empty()) front += R"("default":)" + field.default_json + ",";
  return front + field.json.substr(1);
}

// A block: its keys, the required ones, and no other key.
template <typename T>
std::string ObjectJson(const std::vector<Field<T>>& schema) {
  std::string properties, required;
  for (const auto& field : schema) {
    properties += (properties.empty() ? "\"" : ",\"") + std::string(field.key) +
                  "\":" + DocumentedJson(field);
    if (field.required)
      required += (required.empty() ? "\"" : ",\"") + std::string(field.key) + "\"";
  }
  return R"({"type":"object","properties":{)" + properties + R"(},"required":[)" + required +
         R"(],"additionalProperties":false})";
}

// What each reader takes.
template <typename V>
std::string ReaderJson(Reader<V> reader) {
  if constexpr (std::is_enum_v<V>) return EnumJson<V>();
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
Field<T> Member(const char* key, bool required, Reader<V> reader, V T::*member, const char* doc,
                const char* default_json = "") {
  return {key,
          required,
          [reader, member](const Context& ctx, const YAML::Node& v, const std::string& path,
                           T& out) { out.*member = reader(ctx, v, path); },
          ReaderJson(reader),
          doc,
          default_json};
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
               Finish<B> finish, const char* doc) {
  return {
      key, required,
      [&schema, member, finish](const Context& ctx, const YAML::Node& v, const std::string& path,
                                T& out) { ReadBlock(ctx, v, path, schema, out.*member, finish); },
      ObjectJson(schema), doc};
}

// A key whose value is a mapping of named entries, each read by `schema`.
template <typename T, typename E>
Field<T> Entries(const char* key, bool required, const std::vector<Field<E>>& schema,
                 std::vector<E> T::*member, Finish<E> finish, const char* doc) {
  return {key, required,
          [&schema, member, finish](const Context& ctx, const YAML::Node& v,
                                    const std::string& path, T& out) {
            ReadNamedEntries(ctx, v, path, schema, out.*member, finish);
          },
          MapJson(ObjectJson(schema)), doc};
}

// ---- Rows from an options struct's declarations (option_fields.hpp) --------------------------

// The JSON Schema of a declared field of type V: its type and its domain.
template <typename V>
std::string OptionJson(const OptionInfo& info) {
  if constexpr (std::is_enum_v<V>) {
    return EnumJson<V>();
  } else if constexpr (std::is_same_v<V, bool>) {
    return R"({"type":"boolean"})";
  } else {
    const Domain& d = info.domain;
    std::string type = std::is_integral_v<V> ? R"({"type":"integer")" : R"({"type":"number")";
    if (std::isfinite(d.low))
      type +=
          std::string(d.low_open ? R"(,"exclusiveMinimum":)" : R"(,"minimum":)") + LimitText(d.low);
    if (std::isfinite(d.high))
      type += std::string(d.high_open ? R"(,"exclusiveMaximum":)" : R"(,"maximum":)") +
              LimitText(d.high);
    if (d.even) type += R"(,"multipleOf":2)";
    return type + "}";
  }
}

// A declared field's default as JSON.
template <typename V>
std::string DefaultJson(const V& value) {
  if constexpr (std::is_enum_v<V>) {
    return JsonText(ToString(value));
  } else if constexpr (std::is_same_v<V, bool>) {
    return value ? "true" : "false";
  } else {
    return LimitText(static_cast<double>(value));
  }
}

// A declared field's value from the file; its domain is checked with the struct's Check().
template <typename V>
V ReadOption(const Context& ctx, const YAML::Node& v, const std::string& path) {
  if constexpr (std::is_enum_v<V>) {
    const auto value = Parse<V>(ReadString(ctx, v, path));
    if (!value) ctx.Fail(v, path, "expected " + NameList<V>() + ", found " + Describe(v));
    return *value;
  } else if constexpr (std::is_same_v<V, bool>) {
    return ReadBool(ctx, v, path);
  } else if constexpr (std::is_same_v<V, std::uint64_t>) {
    return ReadSeed(ctx, v, path);
  } else if constexpr (std::is_integral_v<V>) {
    return ReadInt(ctx, v, path);
  } else {
    return ReadNumber(ctx, v, path);
  }
}

// One row per declared field of the options that `get` finds in a block's struct T, every one
// a model file may hold (all but the run settings).
template <typename T, typename Options, typename Get>
std::vector<Field<T>> DeclaredRows(Get get) {
  std::vector<Field<T>> rows;
  const Options defaults{};
  Options::Fields(defaults, [&](const auto& prototype, const OptionInfo& info) {
    using V = std::decay_t<decltype(prototype)>;
    if (info.run_setting) return;
    const std::string key = info.key;
    rows.push_back(
        {info.key, info.required,
         [get, key](const Context& ctx, const YAML::Node& v, const std::string& path, T& out) {
           Options::Fields(get(out), [&](auto& value, const OptionInfo& field) {
             if constexpr (std::is_same_v<std::decay_t<decltype(value)>, V>)
               if (key == field.key) value = ReadOption<V>(ctx, v, path);
           });
         },
         OptionJson<V>(info), info.doc, info.required ? "" : DefaultJson(prototype)});
  });
  return rows;
}
// The options in a member of the block (study.pareto.population: StudySpec::Pareto::options).
template <typename T, typename Options>
std::vector<Field<T>> OptionRows(Options T::*member) {
  return DeclaredRows<T, Options>([member](T& out) -> Options& { return out.*member; });
}
// A block that is the options struct itself (speeds:, protocol:).
template <typename Options>
std::vector<Field<Options>> OwnRows() {
  return DeclaredRows<Options, Options>([](Options& out) -> Options& { return out; });
}

// Rows of a block: its own, then those of its options.
template <typename T>
std::vector<Field<T>> Rows(std::vector<Field<T>> own, const std::vector<Field<T>>& options) {
  own.insert(own.end(), options.begin(), options.end());
  return own;
}

// A violated constraint of an options struct, reported at its key (or at the block when the
// key is absent and the default is what violates it).
inline void FailIf(const Context& ctx, const YAML::Node& block, const std::string& path,
                   const std::optional<Violation>& violation) {
  if (!violation) return;
  const YAML::Node key = block[violation->field];
  throw ViolationError(*violation, ctx.MarkOf(key ? key : block), Join(path, violation->field));
}

// A list of names.
inline std::vector<std::string> ReadNames(const Context& ctx, const YAML::Node& list,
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

}  // namespace torsion::internal
