// disney: Burley 2012's principled BRDF, term by term as in BRDF Explorer's
// reference shader (wdas/brdf, src/brdfs/disney.brdf): Schlick-weighted
// diffuse retro-reflection, the Hanrahan-Krueger-like subsurface lobe,
// sheen, an anisotropic GGX (GTR2) specular lobe with separable Smith GGX
// shadowing, and a GTR1 clearcoat lobe. baseColor is gamma-encoded, as in
// the shader (Cdlin = baseColor^2.2).
//
// Components are evaluated one channel at a time, but the shader's tint
// colour Ctint = Cdlin / luminance(Cdlin) mixes the three channels of
// baseColor. So specularTint and sheenTint are not parameters here: they
// are 0, and with them the lobe is exactly BRDF Explorer's disney.brdf.
#pragma once

#include "model/components/common.h"

namespace alta::model {

struct Disney : ComponentOf<Disney> {
  static const ComponentInfo& info_of() {
    static const ComponentInfo info{
        "disney",
        ComponentKind::kLobe,
        {{"baseColor", 0.5, 0.0, 1.0, true, "base colour, gamma-encoded (linear: baseColor^2.2)"},
         {"metallic", 0.0, 0.0, 1.0, false, "dielectric (0) to metal (1)"},
         {"subsurface", 0.0, 0.0, 1.0, false, "diffuse (0) to subsurface lobe (1)"},
         {"specular", 0.5, 0.0, 1.0, false, "specular amount (0.5: F0 = 0.04)"},
         {"roughness", 0.5, 0.0, 1.0, false, "roughness (alpha = roughness^2)"},
         {"anisotropic", 0.0, 0.0, 1.0, false, "anisotropy of the specular lobe"},
         {"sheen", 0.0, 0.0, 1.0, false, "grazing sheen"},
         {"clearcoat", 0.0, 0.0, 1.0, false, "clearcoat amount"},
         {"clearcoatGloss", 1.0, 0.0, 1.0, false, "clearcoat gloss"}},
        "((1/pi) mix(Fd, ss, subsurface) Cdlin + FH sheen) (1 - metallic) + Gs Fs Ds + 0.25 "
        "clearcoat Gr Fr Dr, as in BRDF Explorer's disney.brdf with specularTint = sheenTint = 0: "
        "Cdlin = baseColor^2.2, FL, FV, FH = Schlick weights (1 - c)^5 of cos_i, cos_o, v.h, "
        "Fd90 = 0.5 + 2 (v.h)^2 roughness, Fd = mix(1, Fd90, FL) mix(1, Fd90, FV), "
        "Fss = mix(1, (v.h)^2 roughness, FL) mix(1, (v.h)^2 roughness, FV), "
        "ss = 1.25 (Fss (1 / (cos_i + cos_o) - 0.5) + 0.5), aspect = sqrt(1 - 0.9 anisotropic), "
        "ax = max(0.001, roughness^2 / aspect), ay = max(0.001, roughness^2 aspect), "
        "Ds = 1 / (pi ax ay (hx^2 / ax^2 + hy^2 / ay^2 + hz^2)^2), "
        "Fs = mix(mix(0.08 specular, Cdlin, metallic), 1, FH), "
        "Gs = g(L) g(V), g(w) = 1 / (wz + sqrt((wx ax)^2 + (wy ay)^2 + wz^2)), "
        "Dr = (a^2 - 1) / (pi log(a^2) (1 + (a^2 - 1) cos_h^2)), a = mix(0.1, 0.001, "
        "clearcoatGloss), Fr = mix(0.04, 1, FH), Gr = r(cos_i) r(cos_o), r(c) = 1 / (c + "
        "sqrt(0.0625 + c^2 - 0.0625 c^2))"};
    return info;
  }
  template <class T>
  static T evaluate(const T* p, const Geometry& g) {
    using detail::recip;
    using detail::sqr;
    using std::log;
    using std::pow;
    using std::sqrt;
    const double nl = g.cos_i, nv = g.cos_o, nh = g.cos_h, lh = g.v_dot_h;
    if (!(nl > 0 && nv > 0)) return T(0.0);
    const T& base = p[0];
    const T& metallic = p[1];
    const T& subsurface = p[2];
    const T& specular = p[3];
    const T& roughness = p[4];
    const T& anisotropic = p[5];
    const T& sheen = p[6];
    const T& clearcoat = p[7];
    const T& gloss = p[8];

    const T cdlin = pow(base, 2.2);
    const T cspec0 = (specular * 0.08) * (1.0 - metallic) + cdlin * metallic;

    const double fl = detail::schlick_weight(nl), fv = detail::schlick_weight(nv);
    const T fd90 = 0.5 + (2.0 * lh * lh) * roughness;
    const T fd = ((1.0 - fl) + fd90 * fl) * ((1.0 - fv) + fd90 * fv);
    const T fss90 = (lh * lh) * roughness;
    const T fss = ((1.0 - fl) + fss90 * fl) * ((1.0 - fv) + fss90 * fv);
    const T ss = 1.25 * (fss * (1.0 / (nl + nv) - 0.5) + 0.5);

    const T aspect = sqrt(1.0 - anisotropic * 0.9);
    T ax = sqr(roughness) * recip(aspect);
    T ay = sqr(roughness) * aspect;
    if (ax < 0.001) ax = T(0.001);
    if (ay < 0.001) ay = T(0.001);
    const T ds = recip(detail::kPi * ax * ay *
                       sqr(sqr(g.H[0] * recip(ax)) + sqr(g.H[1] * recip(ay)) + nh * nh));
    const double fh = detail::schlick_weight(lh);
    const T fs = cspec0 * (1.0 - fh) + fh;
    const T gs = recip(nl + sqrt(sqr(g.L[0] * ax) + sqr(g.L[1] * ay) + nl * nl)) *
                 recip(nv + sqrt(sqr(g.V[0] * ax) + sqr(g.V[1] * ay) + nv * nv));

    const T fsheen = fh * sheen;

    const T a = 0.1 * (1.0 - gloss) + 0.001 * gloss;
    T dr;
    if (a >= 1.0) {
      dr = T(detail::kInvPi);
    } else {
      const T a2 = a * a;
      dr = (a2 - 1.0) * recip(detail::kPi * log(a2) * (1.0 + (a2 - 1.0) * (nh * nh)));
    }
    const double fr = 0.04 * (1.0 - fh) + fh;
    auto smith_ggx = [](double n) {
      const double a = 0.0625, b = n * n;
      return 1.0 / (n + std::sqrt(a + b - a * b));
    };
    const double gr = smith_ggx(nl) * smith_ggx(nv);

    const T diffuse =
        (detail::kInvPi * cdlin) * (fd * (1.0 - subsurface) + ss * subsurface) + fsheen;
    return diffuse * (1.0 - metallic) + gs * fs * ds + clearcoat * (0.25 * gr * fr) * dr;
  }
};

}  // namespace alta::model
