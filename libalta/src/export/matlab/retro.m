% The Octave / MATLAB translations of libalta/src/model/components/retro.h,
% function for function, over N samples at once (see
% libalta/src/export/README.md).

function r = alta_retro_beckmann(ks, alpha, g)
  r = zeros(size(g.cos_i));
  [kz, kxy2] = alta_back_z(g);
  ok = kz > 0;
  c2 = kz(ok) .* kz(ok);
  a2 = alpha .* alpha;
  r(ok) = ks .* exp(-(kxy2(ok) ./ c2) ./ a2) .* (1 ./ ((4 .* pi .* c2 .* c2) .* a2));
end

function r = alta_retro_blinn(ks, n, g)
  r = zeros(size(g.cos_i));
  kz = alta_back_z(g);
  ok = kz > 0;
  r(ok) = ks .* kz(ok) .^ n;
end

function r = alta_retro_schlick(f0, g)
  lr = -g.Lx .* g.Vx - g.Ly .* g.Vy + g.Lz .* g.Vz;
  % max(0, x) is std::max(0.0, x) here: both give 0 for a NaN.
  kr = sqrt(max(0, 0.5 .* (1 + lr)));
  r = f0 + (1 - f0) .* alta_schlick_weight(kr);
end
