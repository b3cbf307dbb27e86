// A model: a sum of terms, each a lobe times factors, with named
// parameters, per channel or shared across channels.
//
//   auto m = Model::parse("lambert + beckmann", 3);   // RGB
//   m.evaluate(geometry, rgb);                        // current values
//
// A fitter sees only the model's free parameters, as one flat vector x
// (free_count() values, named by free_names()); fixed parameters are
// constants. evaluate<T>(x, ...) computes every channel from x for any
// scalar type, so that the same code gives values and Jacobians.
#pragma once

#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <type_traits>
#include <vector>

#include "alta/error.h"
#include "alta/model/fit_summary.h"
#include "alta/model/geometry.h"
#include "alta/model/origin.h"
#include "alta/model/rational_model.h"
#include "alta/model/slots.h"
#include "alta/model/term.h"
#include "alta/param/parametrization.h"

namespace alta::model {

class Model {
 public:
  // Parses 'lambert + ggx*schlick*smith' for data with `channels` values
  // per sample. Throws UsageError naming an unknown component or a term
  // without exactly one lobe.
  static Model parse(const std::string& expression, int channels);

  // A rational model: function of coordinates in parametrization. Throws
  // DataError when the function's dimension is not the parametrization's.
  static Model from_rational(param::Parametrization parametrization,
                             rational::RationalFunction function);

  // "lambert + beckmann"; for a rational model "rational(chebyshev, np 4,
  // nq 4)", which Model::parse does not read.
  std::string expression() const;
  int channels() const { return channels_; }
  // Empty for a rational model.
  const std::vector<Term>& terms() const { return terms_; }
  // The rational function, or nullptr for a model of analytic terms.
  const RationalModel* rational() const { return rational_ ? &*rational_ : nullptr; }

  // The parameter "label.name" ("beckmann.alpha"), or "name" when only one
  // component has it. Throws UsageError naming the choices otherwise.
  Parameter& parameter(const std::string& qualified_name);
  const Parameter& parameter(const std::string& qualified_name) const;
  // Every parameter, as "label.name", in model order.
  std::vector<std::string> parameter_names() const;

  // Makes a parameter shared (one value, the mean of the channels') or per
  // channel (the shared value copied to every channel).
  void set_shared(const std::string& qualified_name, bool shared);

  // The free parameters, flattened: "lambert.kd[0]" ... "beckmann.alpha".
  int free_count() const { return static_cast<int>(free_slots_.size()); }
  std::vector<std::string> free_names() const;
  void get_free(double* x) const;
  void set_free(const double* x);
  void free_bounds(double* lower, double* upper) const;
  // Where free parameter i lives: terms()[term].factors[factor]
  // .parameters[parameter], its value for `channel` (-1: shared).
  struct FreeSlot {
    std::size_t term, factor, parameter;
    int channel;
  };
  const FreeSlot& free_slot(int i) const { return free_slots_[static_cast<std::size_t>(i)]; }

  // Every channel of the model at g, from the free parameters x.
  template <class T>
  void evaluate(const T* x, const Geometry& g, T* out) const;
  // Every channel at g, with the parameters' current values.
  void evaluate(const Geometry& g, double* out) const;
  // Every channel at n samples whose coordinates (n * dimension) are in
  // parametrization p, sample-major into out (n * channels()): analytic
  // models convert them to directions; a rational model takes them as they
  // are when p is its own parametrization, and converts them through
  // directions otherwise. Throws DataError when the model cannot be
  // reached from p (directions from UNKNOWN_INPUT, or another
  // non-directional space than the model's).
  void evaluate(param::Parametrization p, int dim_in, const double* coords, std::size_t n,
                double* out) const;
  // Throws the DataError evaluate(p, ...) would, before any sample.
  void check_reachable_from(param::Parametrization p, int dim_in) const;
  // Whether evaluate() computes the component at flat index `factor` (the
  // factors of every term, in model order) once, on the first channel, as
  // a shape scaled per channel by its first parameter: the component scales
  // with its first parameter, every other one is shared, and it is among
  // the first kMaxCachedShapes. Exports reproduce the same order of
  // operations through this.
  bool caches_shape(std::size_t factor) const {
    return factor < kMaxCachedShapes && factor < scaled_shape_.size() && scaled_shape_[factor];
  }

  ModelOrigin& origin() { return origin_; }
  const ModelOrigin& origin() const { return origin_; }
  FitSummary& fit_summary() { return fit_; }
  const FitSummary& fit_summary() const { return fit_; }

  // Recomputes the free-parameter layout after parameters were changed
  // (fixed, shared, values replaced). Called by every mutator here.
  void relayout();

  // For readers of model files: builds a model from its terms.
  static Model from_terms(std::vector<Term> terms, int channels);

 private:
  // Where one channel's value of one parameter comes from: x[slot] when
  // slot >= 0, else the constant.
  struct Source {
    int slot;
    double constant;
  };

  int channels_ = 1;
  std::vector<Term> terms_;
  std::optional<RationalModel> rational_;
  FitSummary fit_;
  ModelOrigin origin_;
  std::vector<FreeSlot> free_slots_;
  // sources_[offsets_[term][factor] + channel * nparams + k]
  std::vector<std::vector<std::size_t>> offsets_;
  std::vector<Source> sources_;
  std::vector<double> current_;  // the free parameters' values
  // Per component in model order: scaled by its first parameter, with every
  // other parameter shared across channels.
  std::vector<bool> scaled_shape_;
};

template <class T>
void Model::evaluate(const T* x, const Geometry& g, T* out) const {
  static_assert(std::is_trivially_destructible_v<T>);
  detail::Slots<T, kMaxComponentParameters> p;
  // Shapes of the components scaled by their first parameter, evaluated on
  // the first channel and reused by the others.
  detail::Slots<T, kMaxCachedShapes> shape;
  std::size_t flat = 0;
  for (int c = 0; c < channels_; ++c) {
    T sum(0.0);
    flat = 0;
    for (std::size_t t = 0; t < terms_.size(); ++t) {
      const auto& factors = terms_[t].factors;
      T product(1.0);
      for (std::size_t f = 0; f < factors.size(); ++f, ++flat) {
        const std::size_t n = factors[f].parameters.size();
        const Source* src = &sources_[offsets_[t][f] + static_cast<std::size_t>(c) * n];
        if (n == 0) {
          product *= factors[f].component->evaluate(p.data(), g);
          continue;
        }
        const T scale = src[0].slot >= 0 ? x[src[0].slot] : T(src[0].constant);
        if (caches_shape(flat)) {
          if (c == 0) {
            p.set(0, T(1.0));
            for (std::size_t k = 1; k < n; ++k)
              p.set(k, src[k].slot >= 0 ? x[src[k].slot] : T(src[k].constant));
            shape.set(flat, factors[f].component->evaluate(p.data(), g));
          }
          product *= scale * shape[flat];
          continue;
        }
        p.set(0, scale);
        for (std::size_t k = 1; k < n; ++k)
          p.set(k, src[k].slot >= 0 ? x[src[k].slot] : T(src[k].constant));
        product *= factors[f].component->evaluate(p.data(), g);
      }
      sum += product;
    }
    out[c] = sum;
  }
}

}  // namespace alta::model
