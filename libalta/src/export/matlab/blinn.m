% The Octave / MATLAB translations of libalta/src/model/components/blinn.h,
% function for function, over N samples at once (see
% libalta/src/export/README.md).

function r = alta_blinn(ks, n, g)
  r = zeros(size(g.cos_i));
  ok = g.cos_h > 0;
  g = alta_rows(g, ok);
  r(ok) = ks .* g.cos_h .^ n;
end

function r = alta_blinn_phong_normalized(ks, n, g)
  r = zeros(size(g.cos_i));
  ok = g.cos_h > 0;
  g = alta_rows(g, ok);
  r(ok) = ks .* ((n + 2) .* (0.5 .* (1 / pi))) .* g.cos_h .^ n;
end
