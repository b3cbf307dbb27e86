// What every shader starts with: Geometry::from_cartesian (geometry.h) in
// single precision, for directions in the model's frame.

const float ALTA_PI = 3.14159265358979323846;

struct AltaGeometry {
  vec3 V;
  vec3 L;
  vec3 H;
  float cos_o;
  float cos_i;
  float cos_h;
  float v_dot_h;
  float v_dot_l;
};

AltaGeometry alta_geometry(vec3 v, vec3 l) {
  AltaGeometry g;
  g.V = v;
  g.L = l;
  vec3 h = v + l;
  float n = length(h);
  g.H = n > 1.0e-12 ? h / n : vec3(0.0, 0.0, 1.0);
  g.cos_o = v.z;
  g.cos_i = l.z;
  g.cos_h = g.H.z;
  g.v_dot_h = dot(v, g.H);
  g.v_dot_l = dot(v, l);
  return g;
}
