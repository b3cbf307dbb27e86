% The Octave / MATLAB translations of libalta/src/model/components/lafortune.h,
% function for function, over N samples at once (see
% libalta/src/export/README.md).

function r = alta_lafortune(ks, cxy, cz, n, g)
  r = zeros(size(g.cos_i));
  d = cxy .* (g.Lx .* g.Vx + g.Ly .* g.Vy) + cz .* (g.Lz .* g.Vz);
  ok = d > 0;
  r(ok) = ks .* d(ok) .^ n;
end

function r = alta_lafortune_aniso(ks, cx, cy, cz, n, g)
  r = zeros(size(g.cos_i));
  d = cx .* (g.Lx .* g.Vx) + cy .* (g.Ly .* g.Vy) + cz .* (g.Lz .* g.Vz);
  ok = d > 0;
  r(ok) = ks .* d(ok) .^ n;
end
