% The Octave / MATLAB translations of libalta/src/model/components/disney.h,
% function for function, over N samples at once (see
% libalta/src/export/README.md).

% disney.h's evaluate, statement for statement (recip(x) as 1 ./ x).
function r = alta_disney(baseColor, metallic, subsurface, specular, roughness, anisotropic, sheen, clearcoat, clearcoatGloss, g)
  r = zeros(size(g.cos_i));
  ok = g.cos_i > 0 & g.cos_o > 0;
  g = alta_rows(g, ok);
  nl = g.cos_i;
  nv = g.cos_o;
  nh = g.cos_h;
  lh = g.v_dot_h;
  cdlin = alta_pow(baseColor, 2.2);
  cspec0 = (specular .* 0.08) .* (1 - metallic) + cdlin .* metallic;
  fl = alta_schlick_weight(nl);
  fv = alta_schlick_weight(nv);
  fd90 = 0.5 + (2 .* lh .* lh) .* roughness;
  fd = ((1 - fl) + fd90 .* fl) .* ((1 - fv) + fd90 .* fv);
  fss90 = (lh .* lh) .* roughness;
  fss = ((1 - fl) + fss90 .* fl) .* ((1 - fv) + fss90 .* fv);
  ss = 1.25 .* (fss .* (1 ./ (nl + nv) - 0.5) + 0.5);
  aspect = alta_sqrt(1 - anisotropic .* 0.9);
  ax = (roughness .* roughness) .* (1 ./ aspect);
  ay = (roughness .* roughness) .* aspect;
  % Not max(): it would replace a NaN, which C++'s comparison keeps.
  if ax < 0.001
    ax = 0.001;
  end
  if ay < 0.001
    ay = 0.001;
  end
  hx = g.Hx .* (1 ./ ax);
  hy = g.Hy .* (1 ./ ay);
  t = hx .* hx + hy .* hy + nh .* nh;
  ds = 1 ./ (pi .* ax .* ay .* (t .* t));
  fh = alta_schlick_weight(lh);
  fs = cspec0 .* (1 - fh) + fh;
  lx = g.Lx .* ax;
  ly = g.Ly .* ay;
  vx = g.Vx .* ax;
  vy = g.Vy .* ay;
  gs = (1 ./ (nl + sqrt(lx .* lx + ly .* ly + nl .* nl))) .* (1 ./ (nv + sqrt(vx .* vx + vy .* vy + nv .* nv)));
  fsheen = fh .* sheen;
  a = 0.1 .* (1 - clearcoatGloss) + 0.001 .* clearcoatGloss;
  if a >= 1
    dr = 1 / pi;
  else
    a2 = a .* a;
    dr = (a2 - 1) .* (1 ./ (pi .* log(a2) .* (1 + (a2 - 1) .* (nh .* nh))));
  end
  fr = 0.04 .* (1 - fh) + fh;
  b = nl .* nl;
  grl = 1 ./ (nl + sqrt(0.0625 + b - 0.0625 .* b));
  b = nv .* nv;
  grv = 1 ./ (nv + sqrt(0.0625 + b - 0.0625 .* b));
  gr = grl .* grv;
  diffuse = ((1 / pi) .* cdlin) .* (fd .* (1 - subsurface) + ss .* subsurface) + fsheen;
  r(ok) = diffuse .* (1 - metallic) + gs .* fs .* ds + clearcoat .* (0.25 .* gr .* fr) .* dr;
end
