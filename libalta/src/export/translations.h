// The components translated by hand into GLSL and Octave: the files
// libalta/src/export/glsl/*.glsl and matlab/*.m (README.md says how they
// are written), embedded at build time and read here into their functions.
#pragma once

#include <map>
#include <span>
#include <string>
#include <vector>

#include "alta/model/component.h"
#include "export/embedded.h"

namespace alta::exporter {

// One function of a translation file.
struct Function {
  std::string name;        // "alta_beckmann"
  std::string first_line;  // its signature, without the newline
  std::string rest;        // the lines after it, each with its newline
  std::string text() const { return first_line + "\n" + rest; }
};

class Translations {
 public:
  enum class Language { kGlsl, kMatlab };

  static const Translations& glsl();
  static const Translations& matlab();

  // The geometry file's pieces, each followed by a blank line but the last.
  const std::string& preamble() const { return preamble_; }
  // The function translating a component, by the component's name; null
  // when it has none.
  const Function* component(const std::string& component_name) const;
  // The same, after checking that its first line takes the component's
  // parameters, by their names and in their order, then the geometry.
  const Function* component(const model::ComponentInfo& info) const;
  // The helpers the functions call, directly or through other helpers, in
  // the order of the helpers file (where each calls only earlier ones).
  std::vector<const Function*> helpers_called_by(const std::vector<const Function*>& fs) const;
  // Whether a function of that name is defined by any of the files.
  bool defines(const std::string& function_name) const;

 private:
  Translations(std::span<const embedded::File> files, Language language);
  std::vector<std::string> helper_calls(const std::string& text) const;

  Language language_;
  std::string preamble_;
  std::vector<Function> helpers_;
  std::map<std::string, Function> components_;  // by function name
  std::vector<std::string> preamble_functions_;
};

}  // namespace alta::exporter
