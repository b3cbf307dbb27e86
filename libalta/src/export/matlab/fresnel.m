% The Octave / MATLAB translations of libalta/src/model/components/fresnel.h,
% function for function, over N samples at once (see
% libalta/src/export/README.md).

function r = alta_fresnel(eta, g)
  r = alta_fresnel_dielectric(eta, alta_clamp01(g.v_dot_h));
end

function r = alta_schlick(f0, g)
  r = f0 + (1 - f0) .* alta_schlick_weight(g.v_dot_h);
end
