// The GLSL translations of libalta/src/model/components/disney.h, function
// for function (see libalta/src/export/README.md).

// disney.h's evaluate, statement for statement (recip(x) as 1.0 / x).
float alta_disney(float baseColor, float metallic, float subsurface, float specular, float roughness, float anisotropic, float sheen, float clearcoat, float clearcoatGloss, AltaGeometry g) {
  float nl = g.cos_i;
  float nv = g.cos_o;
  float nh = g.cos_h;
  float lh = g.v_dot_h;
  if (!(nl > 0.0 && nv > 0.0)) return 0.0;
  float cdlin = pow(baseColor, 2.2);
  float cspec0 = (specular * 0.08) * (1.0 - metallic) + cdlin * metallic;
  float fl = alta_schlick_weight(nl);
  float fv = alta_schlick_weight(nv);
  float fd90 = 0.5 + (2.0 * lh * lh) * roughness;
  float fd = ((1.0 - fl) + fd90 * fl) * ((1.0 - fv) + fd90 * fv);
  float fss90 = (lh * lh) * roughness;
  float fss = ((1.0 - fl) + fss90 * fl) * ((1.0 - fv) + fss90 * fv);
  float ss = 1.25 * (fss * (1.0 / (nl + nv) - 0.5) + 0.5);
  float aspect = sqrt(1.0 - anisotropic * 0.9);
  float ax = (roughness * roughness) * (1.0 / aspect);
  float ay = (roughness * roughness) * aspect;
  if (ax < 0.001) ax = 0.001;
  if (ay < 0.001) ay = 0.001;
  float hx = g.H.x * (1.0 / ax);
  float hy = g.H.y * (1.0 / ay);
  float t = hx * hx + hy * hy + nh * nh;
  float ds = 1.0 / (ALTA_PI * ax * ay * (t * t));
  float fh = alta_schlick_weight(lh);
  float fs = cspec0 * (1.0 - fh) + fh;
  float lx = g.L.x * ax;
  float ly = g.L.y * ay;
  float vx = g.V.x * ax;
  float vy = g.V.y * ay;
  float gs = (1.0 / (nl + sqrt(lx * lx + ly * ly + nl * nl))) *
             (1.0 / (nv + sqrt(vx * vx + vy * vy + nv * nv)));
  float fsheen = fh * sheen;
  float a = 0.1 * (1.0 - clearcoatGloss) + 0.001 * clearcoatGloss;
  float dr;
  if (a >= 1.0) {
    dr = 1.0 / ALTA_PI;
  } else {
    float a2 = a * a;
    dr = (a2 - 1.0) * (1.0 / (ALTA_PI * log(a2) * (1.0 + (a2 - 1.0) * (nh * nh))));
  }
  float fr = 0.04 * (1.0 - fh) + fh;
  float gr = alta_disney_smith_ggx(nl) * alta_disney_smith_ggx(nv);
  float diffuse = ((1.0 / ALTA_PI) * cdlin) * (fd * (1.0 - subsurface) + ss * subsurface) + fsheen;
  return diffuse * (1.0 - metallic) + gs * fs * ds + clearcoat * (0.25 * gr * fr) * dr;
}
