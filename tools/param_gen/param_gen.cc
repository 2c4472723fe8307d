// tacsim_param_gen: writes a parameter header from its schema (src/FOLDER/NAME.yaml ->
// <build>/generated/FOLDER/NAME.h, included as "FOLDER/NAME.h"). Each field of a parameter
// struct is declared once, in the schema: its key (the C++ member's name), its type, its default
// and its documentation (what `tacsim keys` prints). The header holds the struct with its
// defaults and its `Serialize` list of `a->Visit(key, &field, doc)` calls (core/serialize.h).
//
// Usage: tacsim_param_gen SCHEMA.yaml OUT.h SCHEMA_NAME   (SCHEMA_NAME: the path named in the
// header's "generated from" line, e.g. src/sensors/sensor_params.yaml)
//
// The schema (every key is checked; an unknown one is an error at its line):
//
//   namespace: tacsim::sensors             the C++ namespace of the structs
//   doc: "..."                             the header's comment: what the section is
//   includes: [faults/fault_type.h]        headers the structs need (enums and their name
//                                          tables, nested structs of other schemas); optional
//   structs:                               in declaration order (a struct may hold the ones above)
//     - name: TrackballParams
//       doc: "..."                         optional: the struct's /// comment
//       fields:                            in Visit order, which is the declaration order
//         - key: rate_hz                   the scenario key and the member's name
//           type: double                   bool | int | int64_t | double | std::string |
//                                          std::optional<double> | std::array<double, N> |
//                                          a struct | std::vector<STRUCT> |
//                                          std::map<std::string, STRUCT>
//           default: 20.0                  C++ text for numbers; true | false; the text of a
//                                          string; [a, b, c] for an array; for a struct a
//                                          mapping of its fields' overrides (key: C++ value)
//           doc: "sample rate [Hz]"        required (unless `choices` says it all): one line
//           choices: kTrackballModes       optional: a name table (core/named_values.h) whose
//                                          names (and their docs, unless choice_docs: false)
//                                          are appended to the doc
//           choice_docs: false
//           visit: false                   optional: a member that is no scenario key (set by
//                                          code); its doc becomes a /// comment
//   enums:                                 optional, before the structs: enum-like string
//     - name: FusionMode                   parameters, each an enum class and its name table
//       table: kFusionModes                (core/named_values.h), which a field's `choices` names
//       doc: "`estimator.fusion`: ..."     the enum's /// comment
//       values:                            in enumerator order
//         - name: dual_ball                the scenario's word (snake_case, or SCREAMING_CASE
//                                          as the mission's states); the enumerator is kDualBall
//           doc: "..."                     what `tacsim keys` shows beside it (may be "")
//   views:                                 optional: structs that a component takes, cut out of
//                                          a struct above (no scenario keys of their own)
//     - name: DistancePidParams
//       of: MissionParams                  the struct they are cut from
//       doc: "..."                         optional: the struct's /// comment
//       fields:
//         - key: kp                        the member's name
//           from: pid_kp                   a field of `of`: its type, default and doc
//         - key: period_s                  or a value computed from `of` (named `from` in it),
//           expr: "1.0 / from.planner_rate_hz"  with its own type, default and doc; the
//           type: double                   default must be the expression's value at the
//           default: 0.05                  defaults (a test of the component checks it)
//           doc: "T_s [s]"
//   The header then holds, after the structs, each view and `VIEW ToVIEW(const OF& from)`.
// A schema of names only has `enums:` and no `structs:`.
//
// A number, bool or array field needs its default; a doc must not be empty. The schema is YAML
// in a subset this tool reads without a YAML library (the onboard-only build, which generates the
// estimator's and controller's headers, has none): block mappings and sequences indented with
// spaces, plain scalars (no ": " or " #" inside), double-quoted scalars (\" \\ \n escapes; a
// line break folds to a space, as in YAML), one-line flow sequences [a, "b"], # comments.
#include <cctype>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <map>
#include <memory>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace {

struct SchemaError : std::runtime_error {
  SchemaError(int line, const std::string& what) : std::runtime_error(what), line(line) {}
  int line;
};

// ---- the YAML subset ---------------------------------------------------------------------------

struct Node {
  enum Kind { kScalar, kMap, kSeq } kind = kScalar;
  int line = 0;
  std::string scalar;
  bool quoted = false;
  std::vector<std::pair<std::string, Node>> map;
  std::vector<Node> seq;
};

std::string Trim(const std::string& s) {
  size_t b = s.find_first_not_of(' ');
  if (b == std::string::npos) return "";
  size_t e = s.find_last_not_of(' ');
  return s.substr(b, e - b + 1);
}

class Parser {
 public:
  explicit Parser(std::vector<std::string> lines) : lines_(std::move(lines)) {
    for (size_t i = 0; i < lines_.size(); ++i) {
      if (lines_[i].find('\t') != std::string::npos)
        throw SchemaError(static_cast<int>(i) + 1, "tab character: indent with spaces");
      if (!lines_[i].empty() && lines_[i].back() == '\r') lines_[i].pop_back();
    }
  }

  Node Document() {
    SkipBlank();
    if (at_ >= lines_.size()) throw SchemaError(1, "empty schema");
    Node root = Block(Indent(at_));
    SkipBlank();
    if (at_ < lines_.size()) throw SchemaError(Line(), "unexpected indentation");
    return root;
  }

 private:
  static bool Blank(const std::string& text) {
    std::string t = Trim(text);
    return t.empty() || t[0] == '#';
  }
  void SkipBlank() {
    while (at_ < lines_.size() && Blank(lines_[at_])) ++at_;
  }
  int Indent(size_t i) const { return static_cast<int>(lines_[i].find_first_not_of(' ')); }
  int Line() const { return static_cast<int>(at_) + 1; }
  static bool IsItem(const std::string& text, int indent) {
    return text.compare(indent, 2, "- ") == 0 || Trim(text) == "-";
  }

  // the block whose first line (at_) is indented by `indent`
  Node Block(int indent) {
    Node node;
    node.line = Line();
    if (IsItem(lines_[at_], indent)) {
      node.kind = Node::kSeq;
      while (at_ < lines_.size() && Indent(at_) == indent && IsItem(lines_[at_], indent)) {
        lines_[at_][indent] = ' ';  // the item's content starts two columns in, on this line
        if (Blank(lines_[at_])) {
          ++at_;
          SkipBlank();
          if (at_ >= lines_.size() || Indent(at_) <= indent)
            throw SchemaError(Line(), "empty sequence item");
        }
        node.seq.push_back(Block(Indent(at_)));
        SkipBlank();
      }
    } else if (KeyEnd(lines_[at_]) != std::string::npos) {
      node.kind = Node::kMap;
      while (at_ < lines_.size() && Indent(at_) == indent && !IsItem(lines_[at_], indent)) {
        const std::string& text = lines_[at_];
        size_t colon = KeyEnd(text);
        if (colon == std::string::npos) throw SchemaError(Line(), "expected `key: value`");
        std::string key = Trim(text.substr(0, colon));
        for (const auto& entry : node.map)
          if (entry.first == key) throw SchemaError(Line(), "duplicate key `" + key + "`");
        std::string rest = text.substr(colon + 1);
        int key_line = Line();
        Node value;
        if (Blank(rest)) {
          ++at_;
          SkipBlank();
          if (at_ < lines_.size() &&
              (Indent(at_) > indent || (Indent(at_) == indent && IsItem(lines_[at_], indent)))) {
            value = Block(Indent(at_));
          } else {
            value.line = key_line;  // `key:` alone: an empty scalar
          }
        } else {
          value = Scalar(rest);
        }
        node.map.emplace_back(key, std::move(value));
        SkipBlank();
      }
    } else {
      node = Scalar(lines_[at_]);
      SkipBlank();
    }
    if (at_ < lines_.size() && Indent(at_) > indent)
      throw SchemaError(Line(), "unexpected indentation");
    return node;
  }

  // where a line's `key:` ends (a plain key followed by ": " or the end of the line)
  static size_t KeyEnd(const std::string& text) {
    size_t begin = text.find_first_not_of(' ');
    if (begin == std::string::npos || text[begin] == '"' || text[begin] == '[') {
      return std::string::npos;
    }
    for (size_t i = begin; i < text.size(); ++i) {
      if (text[i] == ':' && (i + 1 == text.size() || text[i + 1] == ' ')) return i;
      if (text[i] == ' ' && i + 1 < text.size() && text[i + 1] == '#') return std::string::npos;
    }
    return std::string::npos;
  }

  // a scalar or flow sequence starting in `text` (the rest of line at_); consumes its lines
  Node Scalar(const std::string& text) {
    Node node;
    node.line = Line();
    std::string t = Trim(text);
    if (t[0] == '"') {
      node.quoted = true;
      size_t pos = text.find('"');
      node.scalar = Quoted(text, pos + 1);
      return node;
    }
    if (t[0] == '[') {
      node.kind = Node::kSeq;
      size_t close = t.rfind(']');
      if (close == std::string::npos || !Blank(t.substr(close + 1)))
        throw SchemaError(Line(), "a flow sequence must close on its line");
      std::string inner = t.substr(1, close - 1);
      ++at_;
      size_t start = 0;
      while (!Trim(inner).empty() && start <= inner.size()) {
        size_t comma = inner.find(',', start);
        std::string item = Trim(
            inner.substr(start, comma == std::string::npos ? std::string::npos : comma - start));
        if (item.empty() || item[0] == '"' || item[0] == '[' || item[0] == '{')
          throw SchemaError(node.line, "flow sequence items are plain scalars");
        Node element;
        element.line = node.line;
        element.scalar = item;
        node.seq.push_back(element);
        if (comma == std::string::npos) break;
        start = comma + 1;
      }
      return node;
    }
    if (t[0] == '{' || t[0] == '\'' || t[0] == '|' || t[0] == '>' || t[0] == '&' || t[0] == '*' ||
        t[0] == '!')
      throw SchemaError(Line(),
                        "unsupported YAML (flow mapping, single quotes, block scalar, "
                        "anchor or tag): use a double-quoted string");
    size_t comment = t.find(" #");
    if (comment != std::string::npos) t = Trim(t.substr(0, comment));
    if (t.find(": ") != std::string::npos)
      throw SchemaError(Line(), "\": \" in a plain scalar: quote it");
    node.scalar = t;
    ++at_;
    return node;
  }

  // a double-quoted scalar from column `pos` of line at_; folds line breaks as YAML does
  std::string Quoted(std::string text, size_t pos) {
    std::string out;
    int start_line = Line();
    for (;;) {
      for (size_t i = pos; i < text.size(); ++i) {
        char c = text[i];
        if (c == '"') {
          if (!Blank(text.substr(i + 1))) throw SchemaError(Line(), "text after a closing quote");
          ++at_;
          return out;
        }
        if (c == '\\') {
          if (i + 1 == text.size()) {  // an escaped line break: no space
            pos = text.size();
            out += '\x01';
            break;
          }
          char e = text[++i];
          if (e == '"' || e == '\\') {
            out += e;
          } else if (e == 'n') {
            out += '\n';
          } else if (e == 't') {
            out += '\t';
          } else {
            throw SchemaError(Line(), std::string("unsupported escape \\") + e);
          }
        } else {
          out += c;
        }
      }
      // the string goes on on the next line
      bool escaped_break = !out.empty() && out.back() == '\x01';
      if (escaped_break) {
        out.pop_back();
      } else {
        while (!out.empty() && out.back() == ' ') out.pop_back();
      }
      ++at_;
      if (at_ >= lines_.size()) throw SchemaError(start_line, "unterminated string");
      text = lines_[at_];
      size_t first = text.find_first_not_of(' ');
      if (first == std::string::npos) {
        out += '\n';
        pos = text.size();
        continue;
      }
      if (!escaped_break && !out.empty() && out.back() != '\n') out += ' ';
      pos = first;
    }
  }

  std::vector<std::string> lines_;
  size_t at_ = 0;
};

// ---- the schema --------------------------------------------------------------------------------

struct Field {
  int line = 0;
  std::string key, type, doc, choices;
  bool choice_docs = true;
  bool visit = true;
  const Node* default_value = nullptr;
};

struct Struct {
  int line = 0;
  std::string name, doc;
  std::vector<Field> fields;
};

struct EnumValue {
  std::string name, doc;
};
struct Enum {
  std::string name, table, doc;
  std::vector<EnumValue> values;
};
struct ViewField {
  Field field;       // type, default and doc: the source field's, or the view's own
  std::string from;  // the source field, or empty
  std::string expr;  // the computed value, or empty
};
struct View {
  int line = 0;
  std::string name, of, doc;
  std::vector<ViewField> fields;
};
struct Schema {
  std::string ns, doc;
  std::vector<std::string> includes;
  std::vector<Enum> enums;
  std::vector<Struct> structs;
  std::vector<View> views;
};

const Node& Get(const Node& map, const std::string& key) {
  for (const auto& entry : map.map)
    if (entry.first == key) return entry.second;
  throw SchemaError(map.line, "missing `" + key + "`");
}

const Node* Find(const Node& map, const std::string& key) {
  for (const auto& entry : map.map)
    if (entry.first == key) return &entry.second;
  return nullptr;
}

void OnlyKeys(const Node& map, const std::set<std::string>& allowed, const std::string& what) {
  if (map.kind != Node::kMap) throw SchemaError(map.line, what + " must be a mapping");
  for (const auto& entry : map.map)
    if (!allowed.count(entry.first))
      throw SchemaError(entry.second.line, "unknown key `" + entry.first + "` in " + what);
}

std::string Text(const Node& node, const std::string& what) {
  if (node.kind != Node::kScalar) throw SchemaError(node.line, what + " must be a scalar");
  return node.scalar;
}

bool Flag(const Node& node, const std::string& what) {
  std::string t = Text(node, what);
  if (t == "true") return true;
  if (t == "false") return false;
  throw SchemaError(node.line, what + " must be true or false");
}

bool IsIdentifier(const std::string& s) {
  if (s.empty() || std::isdigit(static_cast<unsigned char>(s[0]))) return false;
  for (char c : s)
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '_') return false;
  return true;
}

// snake_case or SCREAMING_CASE: letters of one case, digits, underscores, a letter first
bool OneCase(const std::string& name) {
  bool lower = false, upper = false;
  for (char c : name) {
    lower = lower || std::islower(static_cast<unsigned char>(c));
    upper = upper || std::isupper(static_cast<unsigned char>(c));
  }
  return std::isalpha(static_cast<unsigned char>(name[0])) && lower != upper;
}
void ReadEnums(const Node& enums, Schema* schema, std::set<std::string>* names) {
  if (enums.kind != Node::kSeq) throw SchemaError(enums.line, "enums: a list");
  for (const Node& e : enums.seq) {
    OnlyKeys(e, {"name", "table", "doc", "values"}, "an enum");
    Enum out;
    out.name = Text(Get(e, "name"), "name");
    out.table = Text(Get(e, "table"), "table");
    out.doc = Text(Get(e, "doc"), "doc");
    if (!IsIdentifier(out.name) || !IsIdentifier(out.table))
      throw SchemaError(e.line, "bad enum or table name");
    if (!names->insert(out.name).second) throw SchemaError(e.line, out.name + " declared twice");
    if (out.doc.empty()) throw SchemaError(e.line, "enum " + out.name + " has no doc");
    const Node& values = Get(e, "values");
    if (values.kind != Node::kSeq || values.seq.empty())
      throw SchemaError(values.line, "values: a list of at least one");
    std::set<std::string> seen;
    for (const Node& v : values.seq) {
      OnlyKeys(v, {"name", "doc"}, "an enum value");
      EnumValue value{Text(Get(v, "name"), "name"), Text(Get(v, "doc"), "doc")};
      if (!IsIdentifier(value.name) || !OneCase(value.name))
        throw SchemaError(
            v.line, "an enum value's name is snake_case or SCREAMING_CASE: `" + value.name + "`");
      if (!seen.insert(value.name).second)
        throw SchemaError(v.line, out.name + ": value " + value.name + " declared twice");
      out.values.push_back(value);
    }
    schema->enums.push_back(out);
  }
}
const Struct* FindStruct(const Schema& schema, const std::string& name) {
  for (const Struct& s : schema.structs)
    if (s.name == name) return &s;
  return nullptr;
}
const Field* FindField(const Struct& s, const std::string& key) {
  for (const Field& f : s.fields)
    if (f.key == key) return &f;
  return nullptr;
}
void ReadViews(const Node& views, Schema* schema, std::set<std::string>* names) {
  if (views.kind != Node::kSeq) throw SchemaError(views.line, "views: a list");
  for (const Node& v : views.seq) {
    OnlyKeys(v, {"name", "of", "doc", "fields"}, "a view");
    View out;
    out.line = v.line;
    out.name = Text(Get(v, "name"), "name");
    if (!IsIdentifier(out.name)) throw SchemaError(v.line, "bad view name `" + out.name + "`");
    if (!names->insert(out.name).second) throw SchemaError(v.line, out.name + " declared twice");
    out.of = Text(Get(v, "of"), "of");
    const Struct* source = FindStruct(*schema, out.of);
    if (!source) throw SchemaError(v.line, "`of: " + out.of + "`: no such struct above");
    if (const Node* doc = Find(v, "doc")) out.doc = Text(*doc, "doc");
    const Node& fields = Get(v, "fields");
    if (fields.kind != Node::kSeq) throw SchemaError(fields.line, "fields: a list");
    std::set<std::string> keys;
    for (const Node& f : fields.seq) {
      OnlyKeys(f, {"key", "from", "expr", "type", "default", "doc"}, "a view's field");
      ViewField vf;
      const std::string key = Text(Get(f, "key"), "key");
      if (!IsIdentifier(key)) throw SchemaError(f.line, "bad key `" + key + "`");
      if (!keys.insert(key).second)
        throw SchemaError(f.line, out.name + "." + key + " declared twice");
      const Node* from = Find(f, "from");
      const Node* expr = Find(f, "expr");
      if ((from != nullptr) == (expr != nullptr))
        throw SchemaError(f.line, out.name + "." + key + ": either `from` or `expr`");
      if (from) {
        if (Find(f, "type") || Find(f, "default") || Find(f, "doc"))
          throw SchemaError(f.line, out.name + "." + key +
                                        ": a `from` field takes the type, "
                                        "default and doc of its source");
        vf.from = Text(*from, "from");
        const Field* source_field = FindField(*source, vf.from);
        if (!source_field)
          throw SchemaError(from->line, "`from: " + vf.from + "`: no field of " + out.of);
        vf.field = *source_field;
      } else {
        vf.expr = Text(*expr, "expr");
        vf.field.type = Text(Get(f, "type"), "type");
        vf.field.default_value = Find(f, "default");
        if (const Node* doc = Find(f, "doc")) vf.field.doc = Text(*doc, "doc");
        if (vf.field.doc.empty()) throw SchemaError(f.line, out.name + "." + key + " has no doc");
      }
      vf.field.line = f.line;
      vf.field.key = key;
      out.fields.push_back(vf);
    }
    schema->views.push_back(out);
  }
}
Schema Read(const Node& root) {
  Schema schema;
  OnlyKeys(root, {"namespace", "doc", "includes", "enums", "structs", "views"}, "the schema");
  schema.ns = Text(Get(root, "namespace"), "namespace");
  schema.doc = Text(Get(root, "doc"), "doc");
  if (schema.doc.empty()) throw SchemaError(root.line, "the schema's doc is empty");
  if (const Node* includes = Find(root, "includes")) {
    if (includes->kind != Node::kSeq) throw SchemaError(includes->line, "includes: a list");
    for (const Node& i : includes->seq) schema.includes.push_back(Text(i, "an include"));
  }
  std::set<std::string> struct_names;
  if (const Node* enums = Find(root, "enums")) ReadEnums(*enums, &schema, &struct_names);
  const Node* structs_node = Find(root, "structs");
  if (!structs_node && schema.enums.empty())
    throw SchemaError(root.line, "missing `structs` (or `enums`, for a schema of names only)");
  const Node no_structs = [] {
    Node empty;
    empty.kind = Node::kSeq;
    return empty;
  }();
  const Node& structs = structs_node ? *structs_node : no_structs;
  if (structs.kind != Node::kSeq) throw SchemaError(structs.line, "structs: a list");
  for (const Node& s : structs.seq) {
    OnlyKeys(s, {"name", "doc", "fields"}, "a struct");
    Struct out;
    out.line = s.line;
    out.name = Text(Get(s, "name"), "name");
    if (!IsIdentifier(out.name)) throw SchemaError(s.line, "bad struct name `" + out.name + "`");
    if (!struct_names.insert(out.name).second)
      throw SchemaError(s.line, "struct " + out.name + " declared twice");
    if (const Node* doc = Find(s, "doc")) out.doc = Text(*doc, "doc");
    const Node& fields = Get(s, "fields");
    if (fields.kind != Node::kSeq) throw SchemaError(fields.line, "fields: a list");
    std::set<std::string> keys;
    for (const Node& f : fields.seq) {
      OnlyKeys(f, {"key", "type", "default", "doc", "choices", "choice_docs", "visit"}, "a field");
      Field field;
      field.line = f.line;
      field.key = Text(Get(f, "key"), "key");
      if (!IsIdentifier(field.key)) throw SchemaError(f.line, "bad key `" + field.key + "`");
      if (!keys.insert(field.key).second)
        throw SchemaError(f.line, out.name + "." + field.key + " declared twice");
      field.type = Text(Get(f, "type"), "type");
      if (const Node* doc = Find(f, "doc")) field.doc = Text(*doc, "doc");
      if (const Node* choices = Find(f, "choices")) field.choices = Text(*choices, "choices");
      if (const Node* cd = Find(f, "choice_docs")) field.choice_docs = Flag(*cd, "choice_docs");
      if (const Node* visit = Find(f, "visit")) field.visit = Flag(*visit, "visit");
      field.default_value = Find(f, "default");
      if (field.doc.empty() && field.choices.empty())
        throw SchemaError(f.line, out.name + "." + field.key + " has no doc");
      if (!field.choices.empty() && !IsIdentifier(field.choices))
        throw SchemaError(f.line, "choices: the name of a name table");
      out.fields.push_back(field);
    }
    schema.structs.push_back(out);
  }
  if (const Node* views = Find(root, "views")) ReadViews(*views, &schema, &struct_names);
  return schema;
}

// ---- the header --------------------------------------------------------------------------------

std::string CString(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') {
      out += '\\';
      out += c;
    } else if (c == '\n') {
      out += "\\n";
    } else if (c == '\t') {
      out += "\\t";
    } else {
      out += c;
    }
  }
  return out + "\"";
}

// `text` as comment lines of at most 100 columns
std::string Comment(const std::string& text, const std::string& prefix) {
  std::string out, line = prefix;
  std::istringstream paragraphs(text);
  std::string paragraph;
  bool first_paragraph = true;
  while (std::getline(paragraphs, paragraph)) {
    if (!first_paragraph) out += Trim(prefix) + "\n";
    first_paragraph = false;
    std::istringstream words(paragraph);
    std::string word;
    line = prefix;
    bool empty = true;
    while (words >> word) {
      if (!empty && line.size() + 1 + word.size() > 100) {
        out += line + "\n";
        line = prefix;
        empty = true;
      }
      line += (empty ? "" : " ") + word;
      empty = false;
    }
    out += line + "\n";
  }
  return out;
}

bool StartsWith(const std::string& s, const std::string& p) {
  return s.compare(0, p.size(), p) == 0;
}

bool IsNumber(const std::string& t) { return t == "double" || t == "int" || t == "int64_t"; }

// the member declaration of one field
std::string Declaration(const Field& f) {
  const Node* d = f.default_value;
  auto need = [&](bool ok, const std::string& what) {
    if (!ok) throw SchemaError(d ? d->line : f.line, f.key + ": " + what);
  };
  std::string decl = "  " + f.type + " " + f.key;
  if (f.type == "std::string") {
    if (d) decl += " = " + CString(Text(*d, "default"));
  } else if (IsNumber(f.type) || f.type == "bool") {
    need(d != nullptr, f.type + " needs its default");
    std::string v = Text(*d, "default");
    need(!d->quoted && !v.empty(), "the default is C++ text, not a string");
    if (f.type == "bool") need(v == "true" || v == "false", "a bool is true or false");
    decl += " = " + v;
  } else if (StartsWith(f.type, "std::array<")) {
    need(d != nullptr && d->kind == Node::kSeq, "an array's default is a list [a, b, ...]");
    size_t comma = f.type.rfind(',');
    size_t n = std::stoul(f.type.substr(comma + 1));
    need(d->seq.size() == n, "the default has " + std::to_string(d->seq.size()) +
                                 " values, the array " + std::to_string(n));
    decl += "{";
    for (size_t i = 0; i < d->seq.size(); ++i) decl += (i ? ", " : "") + d->seq[i].scalar;
    decl += "}";
  } else if (StartsWith(f.type, "std::optional<") || StartsWith(f.type, "std::vector<") ||
             StartsWith(f.type, "std::map<")) {
    need(d == nullptr, "no default: an optional is unset, a list or map empty");
  } else {  // a struct: its own defaults, or overrides of some of them
    need(IsIdentifier(f.type) || f.type.find("::") != std::string::npos, "unknown type " + f.type);
    if (d) {
      need(d->kind == Node::kMap, "a struct's default is a mapping of field overrides");
      decl += " = [] {\n    " + f.type + " value;\n";
      for (const auto& entry : d->map)
        decl += "    value." + entry.first + " = " + Text(entry.second, "an override") + ";\n";
      decl += "    return value;\n  }()";
    }
  }
  return decl + ";\n";
}

// snake_case or SCREAMING_CASE -> kCamelCase
std::string Enumerator(const std::string& name) {
  std::string out = "k";
  bool upper = true;
  for (char c : name) {
    if (c == '_') {
      upper = true;
      continue;
    }
    const unsigned char u = static_cast<unsigned char>(c);
    out += static_cast<char>(upper ? std::toupper(u) : std::tolower(u));
    upper = false;
  }
  return out;
}
// the name of a field's doc string with its choices
std::string DocName(const std::string& key) { return Enumerator(key) + "Doc"; }

std::string Enums(const Schema& schema) {
  std::ostringstream h;
  for (const Enum& e : schema.enums) {
    h << "\n" << Comment(e.doc, "/// ") << "enum class " << e.name << " {";
    for (size_t i = 0; i < e.values.size(); ++i)
      h << (i ? ", " : " ") << Enumerator(e.values[i].name);
    h << " };\n"
      << "inline constexpr std::array<NamedValue<" << e.name << ">, " << e.values.size() << "> "
      << e.table << " = {{\n";
    for (const EnumValue& v : e.values)
      h << "    {" << e.name << "::" << Enumerator(v.name) << ", " << CString(v.name) << ", "
        << CString(v.doc) << "},\n";
    h << "}};\n";
  }
  return h.str();
}
std::string Header(const Schema& schema, const std::string& schema_name) {
  std::ostringstream h;
  h << "#pragma once\n"
    << Comment("Generated by tacsim_param_gen (tools/param_gen) from " + schema_name +
                   ": do not edit this file, edit the schema, where each field's key, type, "
                   "default and doc are declared once.",
               "// ")
    << "//\n"
    << Comment(schema.doc, "// ") << "\n";
  std::set<std::string> std_headers;
  bool choices = false;
  for (const Struct& s : schema.structs)
    for (const Field& f : s.fields) {
      if (f.type.find("std::array") != std::string::npos) std_headers.insert("array");
      if (f.type.find("int64_t") != std::string::npos) std_headers.insert("cstdint");
      if (f.type.find("std::map") != std::string::npos) std_headers.insert("map");
      if (f.type.find("std::optional") != std::string::npos) std_headers.insert("optional");
      if (f.type.find("std::string") != std::string::npos) std_headers.insert("string");
      if (f.type.find("std::vector") != std::string::npos) std_headers.insert("vector");
      if (!f.choices.empty()) choices = true;
    }
  if (choices) std_headers.insert("string");
  if (!schema.enums.empty()) std_headers.insert("array");
  for (const std::string& s : std_headers) h << "#include <" << s << ">\n";
  std::set<std::string> includes(schema.includes.begin(), schema.includes.end());
  if (choices || !schema.enums.empty()) includes.insert("core/named_values.h");
  if (!std_headers.empty() && !includes.empty()) h << "\n";
  for (const std::string& i : includes) h << "#include \"" << i << "\"\n";
  if (!std_headers.empty() || !includes.empty()) h << "\n";
  h << "namespace " << schema.ns << " {\n" << Enums(schema);
  for (const Struct& s : schema.structs) {
    h << "\n";
    if (!s.doc.empty()) h << Comment(s.doc, "/// ");
    h << "struct " << s.name << " {\n";
    for (const Field& f : s.fields) {
      if (!f.visit) h << Comment(f.doc, "  /// ");
      h << Declaration(f);
    }
    h << "\n  template <typename A>\n  void Serialize(A* a) {\n";
    for (const Field& f : s.fields) {
      if (!f.visit) continue;
      if (f.choices.empty()) {
        h << "    a->Visit(\"" << f.key << "\", &" << f.key << ", " << CString(f.doc) << ");\n";
        continue;
      }
      std::string join = (f.choice_docs ? "JoinNamesWithDocs(" : "JoinNames(") + f.choices + ")";
      std::string doc = f.doc.empty() ? join : CString(f.doc) + " + " + join;
      h << "    static const std::string " << DocName(f.key) << " = " << doc << ";\n"
        << "    a->Visit(\"" << f.key << "\", &" << f.key << ", " << DocName(f.key)
        << ".c_str());\n";
    }
    h << "  }\n};\n";
  }
  for (const View& v : schema.views) {
    h << "\n";
    if (!v.doc.empty()) h << Comment(v.doc, "/// ");
    h << "struct " << v.name << " {\n";
    for (const ViewField& f : v.fields) h << Comment(f.field.doc, "  /// ") << Declaration(f.field);
    h << "};\n\n"
      << "/// The " << v.name << " of a " << v.of << ".\n"
      << "inline " << v.name << " To" << v.name << "(const " << v.of << "& from) {\n"
      << "  " << v.name << " view;\n";
    for (const ViewField& f : v.fields)
      h << "  view." << f.field.key << " = " << (f.expr.empty() ? "from." + f.from : f.expr)
        << ";\n";
    h << "  return view;\n}\n";
  }
  h << "\n}  // namespace " << schema.ns << "\n";
  return h.str();
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 4) {
    std::cerr << "usage: tacsim_param_gen SCHEMA.yaml OUT.h SCHEMA_NAME\n";
    return 2;
  }
  const std::string path = argv[1];
  std::ifstream in(path);
  if (!in) {
    std::cerr << path << ": cannot read\n";
    return 1;
  }
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  std::string header;
  try {
    Parser parser(lines);
    Node root = parser.Document();
    header = Header(Read(root), argv[3]);
  } catch (const SchemaError& e) {
    std::cerr << path << ":" << e.line << ": error: " << e.what() << "\n";
    return 1;
  }
  // an unchanged header is left alone (its time too), so regenerating recompiles nothing
  std::ifstream old(argv[2]);
  std::stringstream old_text;
  old_text << old.rdbuf();
  if (old && old_text.str() == header) return 0;
  std::ofstream out(argv[2]);
  out << header;
  if (!out) {
    std::cerr << argv[2] << ": cannot write\n";
    return 1;
  }
  return 0;
}
