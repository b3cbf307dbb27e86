% The Octave / MATLAB translations of libalta/src/model/components/beckmann.h,
% function for function, over N samples at once (see
% libalta/src/export/README.md).

function r = alta_beckmann(ks, alpha, g)
  r = zeros(size(g.cos_i));
  ok = g.cos_h > 0;
  g = alta_rows(g, ok);
  c2 = g.cos_h .* g.cos_h;
  a2 = alpha .* alpha;
  r(ok) = ks .* exp(-alta_tan2_h(g) ./ a2) .* (1 ./ ((4 .* pi .* c2 .* c2) .* a2));
end
