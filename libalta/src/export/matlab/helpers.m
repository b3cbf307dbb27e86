% The functions the Octave translations call, in an order where each
% calls only earlier ones; an export includes those its components need.
%
% Vectorizing needs care where C++ branches per sample: a component's
% guard selects the rows it computes (alta_rows), so that no value is
% computed where the C++ code returns early, and no row turns complex:
% .^, sqrt, acos and log of a negative number give complex numbers in
% Octave where C++ gives NaN; alta_pow and alta_sqrt give C++'s NaN for
% bases that depend on parameters, and the geometry's bases are positive
% inside the guards.

function s = alta_rows(g, ok)
  % The samples ok of the geometry g.
  s = struct();
  for f = fieldnames(g)'
    s.(f{1}) = g.(f{1})(ok);
  end
end

function y = alta_pow(b, e)
  % std::pow: NaN for a negative base and a non-integer exponent, where
  % .^ would turn every element complex.
  bad = b < 0 & e ~= fix(e);
  if any(bad(:))
    y = abs(b) .^ e;
    odd = b < 0 & mod(e, 2) == 1;
    y(odd) = -y(odd);
    y(bad) = NaN;
  else
    y = b .^ e;
  end
end

function y = alta_sqrt(x)
  % std::sqrt: NaN for a negative x, where sqrt would give a complex number.
  y = NaN(size(x));
  ok = x >= 0;
  y(ok) = sqrt(x(ok));
end

function y = alta_clamp01(x)
  % std::clamp(x, 0, 1), which keeps NaN.
  y = x;
  y(y < 0) = 0;
  y(y > 1) = 1;
end

function w = alta_schlick_weight(c)
  % (1 - c)^5, clamped to [0, 1].
  m = alta_clamp01(1 - c);
  m2 = m .* m;
  w = m2 .* m2 .* m;
end

function F = alta_fresnel_dielectric(eta, c)
  % The unpolarized Fresnel reflectance of a dielectric, for the cosine c.
  g = alta_sqrt(eta .* eta + (c .* c - 1));
  gmc = g - c;
  gpc = g + c;
  r = (c .* gpc - 1) .* (1 ./ (c .* gmc + 1));
  F = 0.5 .* (gmc .* gmc) .* (1 ./ (gpc .* gpc)) .* (1 + r .* r);
end

function t2 = alta_tan2_h(g)
  % tan^2 th_h from the half vector's components: no cancellation near the normal.
  t2 = (g.Hx .* g.Hx + g.Hy .* g.Hy) ./ (g.Hz .* g.Hz);
end

function t = alta_tan_of_cos(c)
  % 0 within rounding of the normal.
  s2 = 1 - c .* c;
  t = zeros(size(c));
  ok = s2 > 0;
  t(ok) = sqrt(s2(ok)) ./ c(ok);
end

function G = alta_cavity(g)
  % Cook and Torrance's V-cavity masking and shadowing.
  G = zeros(size(g.v_dot_h));
  ok = g.v_dot_h > 0;
  ch = g.cos_h(ok);
  vh = g.v_dot_h(ok);
  G(ok) = min(min(1, 2 .* ch .* g.cos_o(ok) ./ vh), 2 .* ch .* g.cos_i(ok) ./ vh);
end

function G1 = alta_smith_beckmann_g1(alpha, c)
  G1 = zeros(size(c));
  ok = c > 0;
  t = alta_tan_of_cos(c(ok));
  v = ones(size(t));
  k = t > 0;
  a = (1 ./ t(k)) .* (1 ./ alpha);
  v(k) = 2 .* (1 ./ (1 + erf(a) + exp(-a .* a) .* (1 ./ (a .* sqrt(pi)))));
  G1(ok) = v;
end

function G1 = alta_smith_ggx_g1(alpha, c)
  G1 = zeros(size(c));
  ok = c > 0;
  t = alta_tan_of_cos(c(ok));
  G1(ok) = 2 .* (1 ./ (1 + sqrt(1 + alpha .* alpha .* (t .* t))));
end

function G1 = alta_walter_g1(alpha, c)
  G1 = zeros(size(c));
  ok = c > 0;
  t = alta_tan_of_cos(c(ok));
  v = ones(size(t));
  k = t > 0;
  a = (1 ./ t(k)) .* (1 ./ alpha);
  w = ones(size(a));
  j = a < 1.6;
  a = a(j);
  w(j) = (3.535 .* a + 2.181 .* a .* a) .* (1 ./ (1 + 2.276 .* a + 2.577 .* a .* a));
  v(k) = w;
  G1(ok) = v;
end

function G1 = alta_sgd_g1(theta, lambda, c, k, theta0)
  % SGD's shadowing for directions at angles theta from the normal.
  G1 = ones(size(theta));
  t = theta - theta0;
  ok = t > 0;
  e = c .* alta_pow(t(ok), k);
  v = 1 + lambda .* (1 - exp(e));
  v(v < 0) = 0;
  v(v > 1) = 1;
  % exp(e) overflows past 709: the clamp then gives 0 whenever lambda > 0.
  if lambda > 0
    v(e > 700) = 0;
  else
    v(e > 700) = 1;
  end
  G1(ok) = v;
end

function [kz, kxy2] = alta_back_z(g)
  % The z of Schlick's back vector normalize(V.x - L.x, V.y - L.y, V.z + L.z),
  % and kx^2 + ky^2; 0 where it is undefined.
  x = g.Vx - g.Lx;
  y = g.Vy - g.Ly;
  z = g.Vz + g.Lz;
  n = sqrt(x .* x + y .* y + z .* z);
  kz = zeros(size(n));
  kxy2 = zeros(size(n));
  ok = n > 1e-12;
  kz(ok) = z(ok) ./ n(ok);
  kx = x(ok) ./ n(ok);
  ky = y(ok) ./ n(ok);
  kxy2(ok) = kx .* kx + ky .* ky;
end
