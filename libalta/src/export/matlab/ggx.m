% The Octave / MATLAB translations of libalta/src/model/components/ggx.h,
% function for function, over N samples at once (see
% libalta/src/export/README.md).

function r = alta_ggx(ks, alpha, g)
  r = zeros(size(g.cos_i));
  ok = g.cos_i > 0 & g.cos_o > 0 & g.cos_h > 0;
  g = alta_rows(g, ok);
  c2 = g.cos_h .* g.cos_h;
  s2 = g.Hx .* g.Hx + g.Hy .* g.Hy;
  a2 = alpha .* alpha;
  t = c2 .* a2 + s2;
  r(ok) = ks .* a2 .* (1 ./ ((4 .* pi .* g.cos_i .* g.cos_o) .* (t .* t)));
end

function r = alta_ggx_aniso(ks, alpha_x, alpha_y, g)
  r = zeros(size(g.cos_i));
  ok = g.cos_i > 0 & g.cos_o > 0 & g.cos_h > 0;
  g = alta_rows(g, ok);
  t = (g.Hx .* g.Hx) .* (1 ./ (alpha_x .* alpha_x)) + (g.Hy .* g.Hy) .* (1 ./ (alpha_y .* alpha_y)) + g.cos_h .* g.cos_h;
  r(ok) = ks .* (1 ./ ((4 .* pi .* g.cos_i .* g.cos_o) .* alpha_x .* alpha_y .* (t .* t)));
end
