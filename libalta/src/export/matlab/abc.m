% The Octave / MATLAB translations of libalta/src/model/components/abc.h,
% function for function, over N samples at once (see
% libalta/src/export/README.md).

function r = alta_abc(A, B, C, ior, g)
  r = zeros(size(g.cos_i));
  ok = g.cos_i > 0 & g.cos_o > 0 & g.cos_h > 0;
  g = alta_rows(g, ok);
  d = A .* alta_pow(1 + B .* (1 - g.cos_h), -C);
  geometry = alta_cavity(g) ./ (pi .* g.cos_i .* g.cos_o);
  r(ok) = alta_fresnel_dielectric(ior, g.v_dot_h) .* d .* geometry;
end
