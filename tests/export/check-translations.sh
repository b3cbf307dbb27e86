#!/usr/bin/env bash
# Checks the components' translations as files (libalta/src/export/README.md):
#
#   bash tests/export/check-translations.sh glsl SRCDIR     glslangValidator
#   bash tests/export/check-translations.sh matlab SRCDIR   GNU Octave
#
# Each translation file is wrapped, after the geometry and helpers files it
# builds on, in a minimal program that calls every function it defines
# with parameters of 0.5: a fragment shader glslangValidator compiles, or
# an Octave script that runs them on 64 pairs of directions and checks
# that each returns a real N-by-1 column. A component file must also
# define the same functions, with the same parameters, as its twin in the
# other language. Prints one line per file; exits 1 if any fails.
set -u -o pipefail
if [ $# -ne 2 ] || { [ "$1" != glsl ] && [ "$1" != matlab ]; } || [ ! -d "$2" ]; then
  echo "usage: bash $0 glsl|matlab SRCDIR" >&2
  exit 2
fi
LANG_=$1
DIR=$2/libalta/src/export/$LANG_
TMP=$(mktemp -d)
trap 'rm -rf "$TMP"' EXIT
failed=0 passed=0

# The calls of every function a file defines, with 0.5 for every number
# and g for the geometry: "type name(arguments)" per line.
functions_of() {
  awk -v lang="$LANG_" '
    function call(name, list, n, i, a, out) {
      n = split(list, a, ", ")
      out = ""
      for (i = 1; i <= n; i++)
        out = out (i > 1 ? ", " : "") (a[i] ~ /^(AltaGeometry )?g$/ ? "g" : "0.5")
      return name "(" out ")"
    }
    lang == "glsl" && match($0, /^(float|vec3) alta_[a-z0-9_]+\(.*\) \{$/) {
      name = substr($2, 1, index($2, "(") - 1)
      list = substr($0, index($0, "(") + 1)
      print $1, call(name, substr(list, 1, length(list) - 3))
    }
    lang == "matlab" && match($0, /^function r = alta_[a-z0-9_]+\(.*\)$/) {
      name = substr($4, 1, index($4, "(") - 1)
      list = substr($0, index($0, "(") + 1)
      print "r", call(name, substr(list, 1, length(list) - 1))
    }' "$1"
}

# The components' signatures a file defines, in either language:
# "alta_ggx(ks, alpha, g)" per line.
signatures_of() {
  sed -n 's/^float \(alta_[a-z0-9_]*(.*AltaGeometry g)\) {$/\1/p; s/^function r = \(alta_[a-z0-9_]*(.*)\)$/\1/p' "$1" |
    sed 's/float //g; s/AltaGeometry //'
}

# Whether a component file and its twin in the other language define the
# same functions.
check_twin() {
  local twin
  if [ "$LANG_" = glsl ]; then twin=$2/libalta/src/export/matlab/$(basename "$1" .glsl).m
  else twin=$2/libalta/src/export/glsl/$(basename "$1" .m).glsl; fi
  [ -f "$twin" ] || { echo "no twin $twin" >"$TMP/out"; return 1; }
  diff <(signatures_of "$1") <(signatures_of "$twin") >"$TMP/out" 2>&1 ||
    { echo "differs from $twin (<: this file, >: the twin)" >>"$TMP/out"; return 1; }
}

check_glsl() {
  local file=$1 shader=$TMP/$(basename "$1" .glsl).frag
  {
    echo "#version 330 core"
    cat "$DIR/geometry.glsl" "$DIR/helpers.glsl"
    [ "$file" = "$DIR/helpers.glsl" ] || cat "$file"
    echo "out vec4 alta_color;"
    echo "void main() {"
    echo "  AltaGeometry g = alta_geometry(normalize(vec3(0.3, 0.1, 0.9)), normalize(vec3(-0.2, 0.4, 0.8)));"
    echo "  float r = 0.0;"
    functions_of "$file" | while read -r type call; do
      if [ "$type" = vec3 ]; then echo "  r += $call.x;"; else echo "  r += $call;"; fi
    done
    echo "  alta_color = vec4(r);"
    echo "}"
  } >"$shader"
  glslangValidator -S frag "$shader" >"$TMP/out" 2>&1
}

check_matlab() {
  local file=$1 script=$TMP/check_$(basename "$1" .m).m
  {
    echo "1;"
    cat "$DIR/geometry.m" "$DIR/helpers.m"
    [ "$file" = "$DIR/helpers.m" ] || cat "$file"
    echo "rand('seed', 1);"
    echo "V = randn(64, 3); V(:, 3) = abs(V(:, 3)); V(1:8, 3) = -V(1:8, 3);"
    echo "L = randn(64, 3); L(:, 3) = abs(L(:, 3)); L(60:64, :) = -V(60:64, :);"
    echo "V = V ./ sqrt(sum(V .^ 2, 2)); L = L ./ sqrt(sum(L .^ 2, 2));"
    echo "g = alta_geometry(V, L);"
    functions_of "$file" | while read -r _ call; do
      echo "r = $call;"
      echo "if ~isreal(r) || ~isequal(size(r), [64 1]), error('${call%%(*}: not a real 64-by-1 column'); end"
    done
  } >"$script"
  octave --no-gui --no-window-system --quiet --no-init-file "$script" >"$TMP/out" 2>&1
}

for file in "$DIR"/*."$( [ "$LANG_" = glsl ] && echo glsl || echo m )"; do
  case $(basename "$file") in geometry.*) continue ;; esac
  if "check_$LANG_" "$file" && { case $(basename "$file") in helpers.*) ;; *) check_twin "$file" "$2" ;; esac; }; then
    echo "ok    $file ($(functions_of "$file" | wc -l) functions called)"
    passed=$((passed + 1))
  else
    echo "FAIL  $file"
    sed 's/^/      /' "$TMP/out"
    failed=$((failed + 1))
  fi
done
echo "$passed passed, $failed failed"
[ "$failed" -eq 0 ] && [ "$passed" -gt 0 ]
