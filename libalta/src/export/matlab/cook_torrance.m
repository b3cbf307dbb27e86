% The Octave / MATLAB translations of libalta/src/model/components/cook_torrance.h,
% function for function, over N samples at once (see
% libalta/src/export/README.md).

function r = alta_cook_torrance(ks, f0, m, g)
  r = zeros(size(g.cos_i));
  ok = g.cos_i > 0 & g.cos_o > 0 & g.cos_h > 0;
  g = alta_rows(g, ok);
  c2 = g.cos_h .* g.cos_h;
  m2 = m .* m;
  f = f0 + (1 - f0) .* alta_schlick_weight(g.v_dot_h);
  geometry = alta_cavity(g) ./ (pi .* pi .* c2 .* c2 .* g.cos_i .* g.cos_o);
  r(ok) = ks .* f .* exp(-alta_tan2_h(g) ./ m2) .* (geometry .* (1 ./ m2));
end
