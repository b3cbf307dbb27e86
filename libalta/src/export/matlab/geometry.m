% Geometry::from_cartesian (geometry.h) for N samples: the rows of V and
% L, each quantity a column.

function g = alta_geometry(V, L)
  % Geometry::from_cartesian, one row per sample.
  g.Vx = V(:, 1);
  g.Vy = V(:, 2);
  g.Vz = V(:, 3);
  g.Lx = L(:, 1);
  g.Ly = L(:, 2);
  g.Lz = L(:, 3);
  hx = g.Vx + g.Lx;
  hy = g.Vy + g.Ly;
  hz = g.Vz + g.Lz;
  n = sqrt(hx .* hx + hy .* hy + hz .* hz);
  % The half vector is the normal where V = -L.
  ok = n > 1e-12;
  g.Hx = zeros(size(n));
  g.Hy = zeros(size(n));
  g.Hz = ones(size(n));
  g.Hx(ok) = hx(ok) ./ n(ok);
  g.Hy(ok) = hy(ok) ./ n(ok);
  g.Hz(ok) = hz(ok) ./ n(ok);
  g.cos_o = g.Vz;
  g.cos_i = g.Lz;
  g.cos_h = g.Hz;
  g.v_dot_h = g.Vx .* g.Hx + g.Vy .* g.Hy + g.Vz .* g.Hz;
  g.v_dot_l = g.Vx .* g.Lx + g.Vy .* g.Ly + g.Vz .* g.Lz;
end
