// A translation file is read as pieces separated by blank lines. A piece's
// leading comment lines (at the start of a line: "//" in GLSL, "%" in
// Octave) are notes for its reader and are dropped; what remains is one
// function, whose first line names it, or nothing. The geometry file is
// the preamble every export starts with; the helpers file holds the
// functions the components call; every other file holds components.
#include "export/translations.h"

#include <set>
#include <sstream>

#include "alta/error.h"
#include "export/plan.h"

namespace alta::exporter {
namespace {

struct Piece {
  std::string first_line, rest;
};

std::vector<Piece> pieces_of(const std::string& text, const std::string& comment) {
  std::vector<Piece> pieces;
  std::istringstream in(text);
  std::string line;
  bool open = false;
  while (std::getline(in, line)) {
    if (line.empty()) {
      open = false;
      continue;
    }
    if (!open) {
      if (line.rfind(comment, 0) == 0) continue;
      pieces.push_back({line, ""});
      open = true;
      continue;
    }
    pieces.back().rest += line + "\n";
  }
  return pieces;
}

bool identifier_char(char c) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_';
}

// The name of the function a piece defines: the first alta_ identifier of
// its first line followed by '('; empty if there is none.
std::string name_in(const std::string& s) {
  for (std::size_t at = s.find("alta_"); at != std::string::npos; at = s.find("alta_", at + 1)) {
    if (at > 0 && identifier_char(s[at - 1])) continue;
    std::size_t end = at;
    while (end < s.size() && identifier_char(s[end])) ++end;
    if (end < s.size() && s[end] == '(') return s.substr(at, end - at);
  }
  return "";
}

std::string name_of(const Piece& piece, const std::string& path) {
  std::string name = name_in(piece.first_line);
  if (name.empty())
    throw Error(ExitCode::kInternal,
                "internal: the translation file " + in_quotes(path) +
                    " has a piece that defines no alta_ function: " + in_quotes(piece.first_line));
  return name;
}

std::string file_stem(const std::string& path) {
  const std::size_t slash = path.rfind('/');
  const std::string name = path.substr(slash == std::string::npos ? 0 : slash + 1);
  return name.substr(0, name.rfind('.'));
}

}  // namespace

Translations::Translations(std::span<const embedded::File> files, Language language)
    : language_(language) {
  const std::string comment = language == Language::kGlsl ? "//" : "%";
  bool has_preamble = false;
  for (const auto& file : files) {
    const std::string stem = file_stem(file.path);
    const auto pieces = pieces_of(file.text, comment);
    if (stem == "geometry") {
      has_preamble = true;
      for (const auto& p : pieces) {
        preamble_ += (preamble_.empty() ? "" : "\n") + p.first_line + "\n" + p.rest;
        const std::string name = name_in(p.first_line);
        if (!name.empty()) preamble_functions_.push_back(name);
      }
      continue;
    }
    for (const auto& p : pieces) {
      Function f{name_of(p, file.path), p.first_line, p.rest};
      if (stem == "helpers") {
        helpers_.push_back(std::move(f));
      } else {
        const std::string name = f.name;
        if (!components_.emplace(name, std::move(f)).second)
          throw Error(ExitCode::kInternal,
                      "internal: two translation files define " + in_quotes(name));
      }
    }
  }
  if (!has_preamble)
    throw Error(ExitCode::kInternal, "internal: no embedded geometry translation file");
}

const Translations& Translations::glsl() {
  static const Translations t(embedded::kGlslTranslations, Language::kGlsl);
  return t;
}

const Translations& Translations::matlab() {
  static const Translations t(embedded::kMatlabTranslations, Language::kMatlab);
  return t;
}

const Function* Translations::component(const std::string& component_name) const {
  const auto it = components_.find(function_name(component_name));
  return it == components_.end() ? nullptr : &it->second;
}

const Function* Translations::component(const model::ComponentInfo& info) const {
  const Function* f = component(info.name);
  if (!f) return nullptr;
  const bool glsl = language_ == Language::kGlsl;
  std::string signature = (glsl ? "float " : "function r = ") + function_name(info.name) + "(";
  for (const auto& p : info.parameters) signature += (glsl ? "float " : "") + p.name + ", ";
  signature += glsl ? "AltaGeometry g) {" : "g)";
  if (f->first_line != signature)
    throw Error(ExitCode::kInternal, std::string("internal: the ") + (glsl ? "GLSL" : "Octave") +
                                         " translation of " + in_quotes(info.name) + " is " +
                                         in_quotes(f->first_line) + ", not " +
                                         in_quotes(signature));
  return f;
}

std::vector<std::string> Translations::helper_calls(const std::string& text) const {
  std::vector<std::string> calls;
  for (const auto& h : helpers_)
    for (std::size_t at = text.find(h.name + "("); at != std::string::npos;
         at = text.find(h.name + "(", at + 1))
      if (at == 0 || !identifier_char(text[at - 1])) {
        calls.push_back(h.name);
        break;
      }
  return calls;
}

std::vector<const Function*> Translations::helpers_called_by(
    const std::vector<const Function*>& fs) const {
  std::set<std::string> needed;
  std::vector<std::string> todo;
  for (const Function* f : fs)
    for (auto& name : helper_calls(f->rest)) todo.push_back(name);
  while (!todo.empty()) {
    const std::string name = todo.back();
    todo.pop_back();
    if (!needed.insert(name).second) continue;
    for (const auto& h : helpers_)
      if (h.name == name)
        for (auto& called : helper_calls(h.rest)) todo.push_back(called);
  }
  std::vector<const Function*> out;
  for (const auto& h : helpers_)
    if (needed.count(h.name)) out.push_back(&h);
  return out;
}

bool Translations::defines(const std::string& function_name) const {
  if (components_.count(function_name)) return true;
  for (const auto& h : helpers_)
    if (h.name == function_name) return true;
  for (const auto& name : preamble_functions_)
    if (name == function_name) return true;
  return false;
}

}  // namespace alta::exporter
