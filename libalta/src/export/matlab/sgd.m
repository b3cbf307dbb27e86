% The Octave / MATLAB translations of libalta/src/model/components/sgd.h,
% function for function, over N samples at once (see
% libalta/src/export/README.md).

% sgd's parameter c is its shadowing scale: v.h is vh here.
function r = alta_sgd(rhoS, alpha, p, kap, f0, f1, lambda, c, k, theta0, g)
  r = zeros(size(g.cos_i));
  ok = g.cos_i > 0 & g.cos_o > 0 & g.cos_h > 0;
  g = alta_rows(g, ok);
  vh = g.v_dot_h;
  f = f0 - vh .* f1 + alta_schlick_weight(vh) .* (1 - f0);
  c2 = g.cos_h .* g.cos_h;
  x = alpha + alta_tan2_h(g) .* (1 ./ alpha);
  d = kap .* exp(-x) .* (1 ./ alta_pow(x, p));
  shadow = alta_sgd_g1(acos(min(g.cos_i, 1)), lambda, c, k, theta0) .* alta_sgd_g1(acos(min(g.cos_o, 1)), lambda, c, k, theta0);
  geometry = 1 ./ (pi .* pi .* c2 .* c2 .* g.cos_i .* g.cos_o);
  r(ok) = rhoS .* f .* d .* shadow .* geometry;
end
