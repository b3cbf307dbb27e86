% The Octave / MATLAB translations of libalta/src/model/components/shadowing.h,
% function for function, over N samples at once (see
% libalta/src/export/README.md).

function r = alta_smith_beckmann(alpha, g)
  r = alta_smith_beckmann_g1(alpha, g.cos_i) .* alta_smith_beckmann_g1(alpha, g.cos_o);
end

function r = alta_smith_ggx(alpha, g)
  r = alta_smith_ggx_g1(alpha, g.cos_i) .* alta_smith_ggx_g1(alpha, g.cos_o);
end

function r = alta_v_cavity(g)
  r = zeros(size(g.cos_i));
  ok = g.cos_i > 0 & g.cos_o > 0;
  g = alta_rows(g, ok);
  r(ok) = alta_cavity(g);
end

function r = alta_walter(alpha, g)
  r = alta_walter_g1(alpha, g.cos_i) .* alta_walter_g1(alpha, g.cos_o);
end
