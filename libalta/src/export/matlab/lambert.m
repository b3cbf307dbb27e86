% The Octave / MATLAB translations of libalta/src/model/components/lambert.h,
% function for function, over N samples at once (see
% libalta/src/export/README.md).

function r = alta_lambert(kd, g)
  r = zeros(size(g.cos_i));
  r(:) = kd .* (1 / pi);
end
