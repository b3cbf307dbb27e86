% The Octave / MATLAB translations of libalta/src/model/components/ward.h,
% function for function, over N samples at once (see
% libalta/src/export/README.md).

function r = alta_ward(ks, alpha_x, alpha_y, g)
  r = zeros(size(g.cos_i));
  ok = g.cos_i > 0 & g.cos_o > 0 & g.cos_h > 0;
  g = alta_rows(g, ok);
  hz2 = g.cos_h .* g.cos_h;
  hx2 = g.Hx .* g.Hx ./ hz2;
  hy2 = g.Hy .* g.Hy ./ hz2;
  e = hx2 .* (1 ./ (alpha_x .* alpha_x)) + hy2 .* (1 ./ (alpha_y .* alpha_y));
  nrm = 4 .* pi .* sqrt(g.cos_i .* g.cos_o);
  r(ok) = ks .* exp(-e) .* (1 ./ (nrm .* alpha_x .* alpha_y));
end

function r = alta_ward_duer(ks, alpha_x, alpha_y, g)
  r = zeros(size(g.cos_i));
  ok = g.cos_i > 0 & g.cos_o > 0 & g.cos_h > 0;
  g = alta_rows(g, ok);
  hz2 = g.cos_h .* g.cos_h;
  hx2 = g.Hx .* g.Hx ./ hz2;
  hy2 = g.Hy .* g.Hy ./ hz2;
  e = hx2 .* (1 ./ (alpha_x .* alpha_x)) + hy2 .* (1 ./ (alpha_y .* alpha_y));
  nrm = 4 .* pi .* (g.cos_i .* g.cos_o);
  r(ok) = ks .* exp(-e) .* (1 ./ (nrm .* alpha_x .* alpha_y));
end

function r = alta_ward_duer_iso(ks, alpha, g)
  r = zeros(size(g.cos_i));
  ok = g.cos_i > 0 & g.cos_o > 0 & g.cos_h > 0;
  g = alta_rows(g, ok);
  a2 = alpha .* alpha;
  nrm = 4 .* pi .* (g.cos_i .* g.cos_o);
  r(ok) = ks .* exp(-alta_tan2_h(g) ./ a2) .* (1 ./ (nrm .* a2));
end

function r = alta_ward_iso(ks, alpha, g)
  r = zeros(size(g.cos_i));
  ok = g.cos_i > 0 & g.cos_o > 0 & g.cos_h > 0;
  g = alta_rows(g, ok);
  a2 = alpha .* alpha;
  nrm = 4 .* pi .* sqrt(g.cos_i .* g.cos_o);
  r(ok) = ks .* exp(-alta_tan2_h(g) ./ a2) .* (1 ./ (nrm .* a2));
end
