% The Octave / MATLAB translations of libalta/src/model/components/ashikhmin_shirley.h,
% function for function, over N samples at once (see
% libalta/src/export/README.md).

function r = alta_ashikhmin_shirley(ks, f0, n, g)
  r = zeros(size(g.cos_i));
  ok = g.cos_i > 0 & g.cos_o > 0 & g.cos_h > 0 & g.v_dot_h > 0;
  g = alta_rows(g, ok);
  f = f0 + (1 - f0) .* alta_schlick_weight(g.v_dot_h);
  geometry = 1 ./ (8 .* pi .* g.v_dot_h .* max(g.cos_i, g.cos_o));
  r(ok) = ks .* (n + 1) .* g.cos_h .^ n .* f .* geometry;
end

function r = alta_ashikhmin_shirley_aniso(ks, f0, nu, nv, g)
  r = zeros(size(g.cos_i));
  ok = g.cos_i > 0 & g.cos_o > 0 & g.cos_h > 0 & g.v_dot_h > 0;
  g = alta_rows(g, ok);
  f = f0 + (1 - f0) .* alta_schlick_weight(g.v_dot_h);
  geometry = 1 ./ (8 .* pi .* g.v_dot_h .* max(g.cos_i, g.cos_o));
  nrm = alta_sqrt((nu + 1) .* (nv + 1));
  % At h = n the exponent is 0 / 0, but cos_h = 1 and the power is 1.
  v = ks .* nrm .* f .* geometry;
  s2 = g.Hx .* g.Hx + g.Hy .* g.Hy;
  j = s2 > 1e-24;
  e = nu .* (g.Hx(j) .* g.Hx(j) ./ s2(j)) + nv .* (g.Hy(j) .* g.Hy(j) ./ s2(j));
  v(j) = ks .* nrm .* g.cos_h(j) .^ e .* f(j) .* geometry(j);
  r(ok) = v;
end
