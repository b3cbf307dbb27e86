#!/usr/bin/env bash
# Checks that the manual and the completions stay true to the binaries.
#
#   bash tests/cli/docs.sh BINDIR SOURCEDIR
#
# For every executable alta-* in BINDIR: every option its --help lists must
# be in the OPTIONS section of man/<tool>.1, in the tool's case of
# completions/alta.bash and in the tool's case of completions/_alta, and the
# tool must be in the TOOLS section of man/alta.7 and in both completions'
# lists of commands. Every man/alta-*.1 must have its binary. Prints one line
# per problem, then "N passed, N failed"; exits 1 on any failure.
set -u

if [[ $# -ne 2 ]]; then
  echo "usage: docs.sh BINDIR SOURCEDIR" >&2
  exit 64
fi
bindir=$1
src=$2
man=$src/man
bash_completion=$src/completions/alta.bash
zsh_completion=$src/completions/_alta

passed=0
failed=0
pass() { passed=$((passed + 1)); }
fail() {
  echo "$*"
  failed=$((failed + 1))
}

# The text of a man page with roff's escapes for '-' and fonts removed.
roff_text() { sed -e 's/\\-/-/g' -e 's/\\f[BIRP]//g' -e 's/\\f(..//g' -e 's/\\&//g' "$1"; }

# The lines of section NAME (".SH NAME" up to the next .SH) of a man page.
man_section() {
  roff_text "$1" | awk -v name="$2" '
    /^\.SH/ { sub(/^\.SH[ \t]+/, ""); gsub(/"/, ""); inside = ($0 == name); next }
    inside'
}

# The case branch of a tool in a completion file ("alta-x)" up to ";;"),
# followed by the definition of "common" when the branch uses it.
completion_case() {
  awk -v tool="$2" '
    !inside && $0 ~ "^[ \t]*\\(?" tool "\\)" { inside = 1 }
    inside { print; if ($0 ~ /;;/) exit }' "$1" >"$tmp/case"
  cat "$tmp/case"
  if grep -q '\$common' "$tmp/case"; then
    awk '
      !inside && /^[ \t]*(local[ \t]+)?common=/ {
        inside = 1; print
        if ($0 !~ /\($/) exit   # a one-line definition
        next
      }
      inside { print; if ($0 ~ /^[ \t]*\)[ \t]*$/) exit }' "$1"
  fi
}

# Whether WORD occurs in TEXT as a whole word, not as part of a longer
# option or name. (A bash regex, not grep: this runs hundreds of times.)
has_word() {
  local re="(^|[^A-Za-z0-9_-])$1([^A-Za-z0-9_-]|\$)"
  [[ $2 =~ $re ]]
}

# The options a tool's --help lists: the first word of each option line
# ("  -o,--output FILE  ..."), split at commas.
help_options() {
  awk '
    /^[^ ]/ { in_options = ($0 ~ /^Options:/); next }
    in_options && /^  -/ {
      n = split($1, names, ",")
      for (i = 1; i <= n; ++i) if (names[i] ~ /^--?[A-Za-z0-9]/) print names[i]
    }' "$tmp/help"
}

tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

for f in "$man/alta.7" "$bash_completion" "$zsh_completion"; do
  if [[ ! -f $f ]]; then
    fail "missing ${f#"$src"/}"
  fi
done

tools=()
for exe in "$bindir"/alta-*; do
  [[ -f $exe && -x $exe ]] && tools+=("$(basename "$exe")")
done
if [[ ${#tools[@]} -eq 0 ]]; then
  fail "no alta-* executables in $bindir"
fi

compdef_line=$(grep -m1 '^#compdef' "$zsh_completion" 2>/dev/null)
# Every tool's case in the zsh completion ends with ';;' before the next
# begins (zsh is not here to parse the file; an unended case swallows the
# next tool's into its _arguments).
unended=$(awk '
  /^[ \t]*alta-[a-z-]+\)[ \t]*$/ { if (open) print open; open = $1 }
  /;;/ { open = "" }
  END { if (open) print open }' "$zsh_completion" 2>/dev/null)
if [[ -n $unended ]]; then
  fail "zsh completion: a case without ';;': $(echo $unended)"
else
  pass
fi
man_tools=$(man_section "$man/alta.7" TOOLS 2>/dev/null)
complete_words=$(sed -n '/^complete /,/[^\\]$/p' "$bash_completion" 2>/dev/null | tr -d '\\')

for tool in "${tools[@]}"; do
  page=$man/$tool.1
  if ! "$bindir/$tool" --help >"$tmp/help" 2>"$tmp/help.err"; then
    fail "$tool: --help failed: $(head -n1 "$tmp/help.err")"
    continue
  fi
  options=$(help_options)
  if [[ -z $options ]]; then
    fail "$tool: --help lists no options"
    continue
  fi
  pass

  man_options=
  if [[ -f $page ]]; then
    man_options=$(man_section "$page" OPTIONS)
    pass
  else
    fail "$tool: no man page man/$tool.1"
  fi
  bash_case=$(completion_case "$bash_completion" "$tool" 2>/dev/null)
  zsh_case=$(completion_case "$zsh_completion" "$tool" 2>/dev/null)

  for opt in $options; do
    if [[ -f $page ]]; then
      if has_word "$opt" "$man_options"; then pass; else
        fail "$tool: $opt is not in the OPTIONS of man/$tool.1"
      fi
    fi
    if has_word "$opt" "$bash_case"; then pass; else
      fail "$tool: $opt is not in completions/alta.bash"
    fi
    if has_word "$opt" "$zsh_case"; then pass; else
      fail "$tool: $opt is not in completions/_alta"
    fi
  done

  if has_word "$tool" "$man_tools"; then pass; else
    fail "$tool: not in the TOOLS of man/alta.7"
  fi
  if has_word "$tool" "$complete_words"; then pass; else
    fail "$tool: not in the complete command of completions/alta.bash"
  fi
  if has_word "$tool" "$compdef_line"; then pass; else
    fail "$tool: not in the #compdef line of completions/_alta"
  fi
done

for page in "$man"/alta-*.1; do
  [[ -e $page ]] || continue
  tool=$(basename "$page" .1)
  if [[ -x $bindir/$tool ]]; then pass; else
    fail "man/$tool.1: no binary $tool in $bindir"
  fi
done

echo "$passed passed, $failed failed"
[[ $failed -eq 0 ]]
