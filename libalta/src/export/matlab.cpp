// alta-export-matlab's function file: the translations of the model's
// components into Octave / MATLAB functions of their parameters and of the
// geometry of N samples at once (matlab/*.m, see README.md), and a main
// function that composes them per channel in the plan's order, shape cache
// included.
//
// Both sides compute in double precision, so the translations keep the
// components' operations in their order, and the tests ask for agreement
// to 1e-12.
#include "alta/export/matlab.h"

#include <set>

#include "alta/error.h"
#include "export/plan.h"
#include "export/rational.h"
#include "export/translations.h"

namespace alta::exporter {
namespace {

// Keywords of Octave and MATLAB, which cannot name a function.
bool is_keyword(const std::string& s) {
  static const std::set<std::string> k = {"break",
                                          "case",
                                          "catch",
                                          "classdef",
                                          "continue",
                                          "do",
                                          "else",
                                          "elseif",
                                          "end",
                                          "end_try_catch",
                                          "end_unwind_protect",
                                          "endclassdef",
                                          "endenumeration",
                                          "endevents",
                                          "endfor",
                                          "endfunction",
                                          "endif",
                                          "endmethods",
                                          "endparfor",
                                          "endproperties",
                                          "endspmd",
                                          "endswitch",
                                          "endwhile",
                                          "enumeration",
                                          "events",
                                          "for",
                                          "function",
                                          "global",
                                          "if",
                                          "methods",
                                          "otherwise",
                                          "parfor",
                                          "persistent",
                                          "properties",
                                          "return",
                                          "spmd",
                                          "switch",
                                          "try",
                                          "until",
                                          "unwind_protect",
                                          "unwind_protect_cleanup",
                                          "while"};
  return k.count(s) > 0;
}

// The component's translation; a DataError when it has none.
const Function& translation(const model::ComponentInfo& info) {
  const Function* f = Translations::matlab().component(info);
  if (!f)
    throw DataError("component " + in_quotes(info.name) + " has no Octave/MATLAB translation yet");
  return *f;
}

// The arguments of a factor's function in channel c; a scale of 1 in place
// of the first with unit_scale.
std::string arguments(const Factor& f, int c, bool unit_scale) {
  std::string a;
  const auto& ids = f.arguments[static_cast<std::size_t>(c)];
  for (std::size_t k = 0; k < ids.size(); ++k)
    a += (k == 0 && unit_scale ? std::string("1") : ids[k]) + ", ";
  return a + "g";
}

}  // namespace

bool has_matlab_translation(const std::string& component_name) {
  return Translations::matlab().component(component_name) != nullptr;
}

void MatlabOptions::validate() const {
  const std::string what = "the function name " + in_quotes(name);
  if (name.empty())
    throw UsageError("the function name is empty; try " + field("name") + " alta_brdf");
  const auto letter = [](char c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z'); };
  bool ok = letter(name[0]);
  for (char c : name) ok &= letter(c) || (c >= '0' && c <= '9') || c == '_';
  if (!ok)
    throw UsageError(what +
                     " is not an identifier: a letter, then letters, digits or '_' (alta_brdf)");
  // MATLAB's namelengthmax: a longer name is cut, and no longer names its file.
  if (name.size() > 63)
    throw UsageError(what + " has " + std::to_string(name.size()) +
                     " characters; MATLAB allows at most 63");
  if (is_keyword(name)) throw UsageError(what + " is a keyword of Octave and MATLAB");
  if (Translations::matlab().defines(name))
    throw UsageError(what + " is taken by a function the file defines for itself");
}

std::string export_matlab(const model::Model& model, const MatlabOptions& options) {
  if (model.rational()) return rational_matlab(model, options);
  options.validate();
  const Plan plan = plan_of(model);
  std::vector<const Function*> functions;
  for (const model::ComponentInfo* info : plan.components) functions.push_back(&translation(*info));

  const std::string C = std::to_string(plan.channels);
  std::string params, once;
  // Per channel, the statements that compute it.
  std::vector<std::string> channel_code(static_cast<std::size_t>(plan.channels));
  for (std::size_t t = 0; t < plan.terms.size(); ++t) {
    const auto& term = plan.terms[t];
    for (std::size_t i = 0; i < term.size(); ++i) {
      const Factor& f = term[i];
      const std::string fn = function_name(f.component->name);
      for (const Value& v : f.values) {
        if (v.id == options.name)
          throw UsageError("the function name " + in_quotes(options.name) +
                           " is taken by the parameter " + in_quotes(v.what));
        params += "  " + v.id + " = " +
                  parameter_literal(v.value, v.what, Digits::kShortest, Point::kAsIs) + ";  % " +
                  v.what + (v.fixed ? " (fixed)" : "") + "\n";
      }
      const std::string value = "f" + std::to_string(f.index + 1);
      if (f.evaluation == Evaluation::kScaledShape)
        once += "  " + value + " = " + fn + "(" + arguments(f, 0, true) + ");  % " + f.label +
                ", scaled per channel by " + f.parameters[0] + "\n";
      else if (f.evaluation == Evaluation::kOnce)
        once +=
            "  " + value + " = " + fn + "(" + arguments(f, 0, false) + ");  % " + f.label + "\n";
      for (int c = 0; c < plan.channels; ++c) {
        std::string factor;
        if (f.evaluation == Evaluation::kScaledShape)
          factor = f.arguments[static_cast<std::size_t>(c)][0] + " .* " + value;
        else if (f.evaluation == Evaluation::kOnce)
          factor = value;
        else
          factor = fn + "(" + arguments(f, c, false) + ")";
        auto& code = channel_code[static_cast<std::size_t>(c)];
        code += i == 0 ? "  p = " + factor + ";\n" : "  p = p .* " + factor + ";\n";
        if (i + 1 == term.size()) code += t == 0 ? "  s = p;\n" : "  s = s + p;\n";
      }
    }
  }

  const std::string& name = options.name;
  std::string upper = name;
  for (char& c : upper)
    if (c >= 'a' && c <= 'z') c = static_cast<char>(c - 'a' + 'A');
  std::string out = "function rho = " + name + "(V, L)\n";
  out += "% " + upper + "  The model '" + plan.expression + "' (" + channel_count(plan.channels) +
         "), written by alta-export-matlab.\n";
  out += "%   rho = " + name +
         "(V, L) is the BRDF, without the cosine factor, at N pairs of\n"
         "%   directions: the rows of V (toward the viewer) and L (toward the light),\n"
         "%   N-by-3 matrices of unit vectors in the model's frame (normal +z, tangent\n"
         "%   +x). rho is N-by-" +
         C +
         ", one column per channel. It computes what libalta's\n"
         "%   Model::evaluate does, with the parameter values below.\n"
         "%   GNU Octave and MATLAB look for this function in the file " +
         name + ".m.\n";
  out +=
      "  if ~ismatrix(V) || ~ismatrix(L) || size(V, 2) ~= 3 || size(L, 2) ~= 3 || "
      "size(V, 1) ~= size(L, 1)\n"
      "    error('" +
      name +
      ": V and L must be N-by-3 matrices with the same number of rows');\n"
      "  end\n";
  out += "  % The model's parameters.\n" + params;
  out += "  g = alta_geometry(double(V), double(L));\n";
  if (!once.empty()) out += "  % Components evaluated once for every channel.\n" + once;
  out += "  rho = zeros(size(V, 1), " + C + ");\n";
  for (int c = 0; c < plan.channels; ++c)
    out += "  % channel " + std::to_string(c) + "\n" + channel_code[static_cast<std::size_t>(c)] +
           "  rho(:, " + std::to_string(c + 1) + ") = s;\n";
  out += "end\n\n";
  out += Translations::matlab().preamble();
  for (const Function* h : Translations::matlab().helpers_called_by(functions))
    out += "\n" + h->text();
  for (std::size_t i = 0; i < functions.size(); ++i) {
    const model::ComponentInfo& info = *plan.components[i];
    out += "\n" + functions[i]->first_line + "\n  % " + info.name + ": " + info.formula + "\n" +
           functions[i]->rest;
  }
  return out;
}

}  // namespace alta::exporter
