# bash completion for alta's tools.
#
# Each tool's options, as its --help lists them; parametrization names after
# --to and --param (those of 2 coordinates for the image tools), from
# 'alta-reparam --list'; metric and fitter names after --metric and
# --fitter; file names for inputs, models and -o.
# tests/cli/docs.sh checks that every option of every tool is here.
#
# bash-completion loads completions by command name: install this file (or a
# link to it) as completions/alta-clip, completions/alta-info and so on, or
# source it from ~/.bashrc.

_alta_files() {
  if declare -F _filedir >/dev/null; then
    _filedir
  else
    compopt -o filenames 2>/dev/null
    mapfile -t COMPREPLY < <(compgen -f -- "$cur")
  fi
}

_alta() {
  local cur=${COMP_WORDS[COMP_CWORD]} prev=
  ((COMP_CWORD > 0)) && prev=${COMP_WORDS[COMP_CWORD - 1]}
  # --opt=value: bash splits at '=', so the option is one word further back.
  if [[ $cur == = ]]; then
    prev=${COMP_WORDS[COMP_CWORD - 1]}
    cur=
  elif [[ $prev == = ]] && ((COMP_CWORD > 1)); then
    prev=${COMP_WORDS[COMP_CWORD - 2]}
  fi
  COMPREPLY=()

  local common='-h --help --version -v --verbose -q --quiet -o --output'
  local opts
  case ${1##*/} in
    alta-read-merl) opts="$common --keep-negative" ;;
    alta-write-merl) opts="$common" ;;
    alta-read-exr) opts="$common --param --min --max --keep-invalid" ;;
    alta-write-exr) opts="$common --float --compression --fill --param --drop-bounds" ;;
    alta-write-png)
      opts="$common --colormap --channel --log --decades --exposure --min --max --scale"
      opts+=" --colorbar --no-colorbar --background --transparent --param"
      ;;
    alta-read-text) opts="$common" ;;
    alta-read-astm) opts="$common --degrees --radians" ;;
    alta-read-table)
      opts="$common --columns --param --degrees --radians --select --lambda-unit --kind --units"
      opts+=" --delimiter --comment"
      ;;
    alta-read-rgl) opts="$common --values --valid --grid --resolution --min --max --cells" ;;
    alta-write-text) opts="$common --binary" ;;
    alta-albedo) opts="$common --theta --points --data --method" ;;
    alta-interpolate)
      opts="$common --method -k --neighbours --power --distance-param --outside"
      opts+=" --grid --resolution --min --max --cells"
      ;;
    alta-moments)
      opts="$common --dims --order --resolution -k --neighbours --alta --measure --model --param"
      opts+=" --min --max --points --json"
      ;;
    alta-reparam) opts="$common --to --list" ;;
    alta-clip) opts="$common --min --max --ymin --ymax" ;;
    alta-color) opts="$common --to --illuminant" ;;
    alta-slice) opts="$common --param --fix --tolerance --list" ;;
    alta-info) opts="$common" ;;
    alta-fit)
      opts="$common -m --model --fitter --metric --loss --loss-scale --weights --max-theta --max-iterations --threads"
      opts+=" --fix --shared --per-channel --require-convergence --init --algorithm --multistart"
      opts+=" --np --nq --numerator-degree --denominator-degree --basis --raw-coordinates"
      opts+=" --allow-poles"
      opts+=" --dt --dt-relative --solver --min-denominator --min-terms --max-terms"
      opts+=" --no-progress --no-global"
      ;;
    alta-eval) opts="$common --grid --resolution --min --max --cells" ;;
    alta-compare) opts="$common --json --tolerance --metric" ;;
    alta-diff) opts="$common --ratio --relative" ;;
    alta-dump) opts="$common --text --close" ;;
    alta-export-cpp) opts="$common" ;;
    alta-export-glsl) opts="$common --explorer" ;;
    alta-export-matlab) opts="$common --name" ;;
    *) return 0 ;;
  esac

  case $prev in
    -o | --output)
      _alta_files
      return 0
      ;;
    --param)
      # The image tools take a parametrization of 2 coordinates; the others any.
      local names dims=2
      case ${1##*/} in alta-moments | alta-slice | alta-read-table) dims=any ;; esac
      names=$(alta-reparam --list 2>/dev/null | awk -v d=$dims 'd == "any" || $2 == d { print $1 }')
      mapfile -t COMPREPLY < <(compgen -W "$names" -- "${cur^^}")
      return 0
      ;;
    --colormap)
      mapfile -t COMPREPLY < <(compgen -W "viridis magma diverging" -- "${cur,,}")
      return 0
      ;;
    --values)
      mapfile -t COMPREPLY < <(compgen -W "auto rgb spectral luminance" -- "${cur,,}")
      return 0
      ;;
    --valid)
      mapfile -t COMPREPLY < <(compgen -W "auto as-is inverted ignore" -- "${cur,,}")
      return 0
      ;;
    --channel | --decades | --exposure | --scale | --background)
      return 0
      ;;
    --illuminant)
      mapfile -t COMPREPLY < <(compgen -W "D65 E" -- "${cur^^}")
      return 0
      ;;
    --compression)
      mapfile -t COMPREPLY < <(compgen -W "none rle zips zip piz pxr24 b44 b44a dwaa dwab" -- "${cur,,}")
      return 0
      ;;
    --to)
      if [[ ${1##*/} == alta-color ]]; then
        mapfile -t COMPREPLY < <(compgen -W "xyz rgb luminance" -- "${cur,,}")
        return 0
      fi
      local names
      names=$("$1" --list 2>/dev/null | cut -f1 | grep -vx UNKNOWN_INPUT)
      mapfile -t COMPREPLY < <(compgen -W "$names" -- "${cur^^}")
      return 0
      ;;
    --param)
      # The parametrizations alta-slice can cut planes of.
      local names
      names=$("$1" --list 2>/dev/null | cut -f1 | sort -u)
      mapfile -t COMPREPLY < <(compgen -W "$names" -- "${cur^^}")
      return 0
      ;;
    --fix)
      # NAME=VALUE of the --param given before it.
      local i param=
      for ((i = 1; i < COMP_CWORD; i++)); do
        [[ ${COMP_WORDS[i]} == --param ]] && param=${COMP_WORDS[i + 1]}
      done
      [[ -n $param ]] || return 0
      local names
      names=$("$1" --list 2>/dev/null | awk -F'\t' -v p="${param^^}" '$1 == p { print $2 "=" }' | tr ',' '\n' | sed 's/=*$/=/')
      compopt -o nospace 2>/dev/null
      mapfile -t COMPREPLY < <(compgen -W "$names" -- "$cur")
      return 0
      ;;
    --grid)
      local names
      names=$(alta-reparam --list 2>/dev/null | cut -f1 | grep -vx UNKNOWN_INPUT)
      mapfile -t COMPREPLY < <(compgen -W "merl $names" -- "$cur")
      return 0
      ;;
    --resolution | --min | --max | --ymin | --ymax)
      # Comma-separated numbers: nothing to complete.
      return 0
      ;;
    --metric)
      local metrics="l2 relative log cosine ngan2005 low2012-e1 low2012-e2 bieron2020-l2 bieron2020-log cube-root"
      [[ ${1##*/} == alta-compare ]] && metrics="l2 linf rms relative log cosine ngan2005 low2012-e1 low2012-e2 bieron2020-l2 bieron2020-log cube-root"
      mapfile -t COMPREPLY < <(compgen -W "$metrics" -- "${cur,,}")
      return 0
      ;;
    --weights)
      mapfile -t COMPREPLY < <(compgen -W "metric intervals" -- "${cur,,}")
      return 0
      ;;
    --loss)
      mapfile -t COMPREPLY < <(compgen -W "squared huber cauchy" -- "${cur,,}")
      return 0
      ;;
    --basis)
      mapfile -t COMPREPLY < <(compgen -W "chebyshev legendre monomial" -- "${cur,,}")
      return 0
      ;;
    --solver)
      mapfile -t COMPREPLY < <(compgen -W "goldfarb-idnani clp cgal ipopt" -- "${cur,,}")
      return 0
      ;;
    --fill | --tolerance | --algorithm | --multistart | --name | --np | --nq | --numerator-degree | --loss-scale | \
      --denominator-degree | --dt | --dt-relative | --min-denominator | --min-terms | --max-terms)
      return 0
      ;;
    --init)
      _alta_files
      return 0
      ;;
    --fitter)
      mapfile -t COMPREPLY < <(compgen -W "ceres eigen ipopt nlopt rational-ls rational-qp rational-parallel rational-dca" -- "${cur,,}")
      return 0
      ;;
    -m | --model | --max-theta | --max-iterations | --threads | --fix | --shared | --per-channel)
      # A model expression, a number or a parameter name: free text.
      return 0
      ;;
  esac

  if [[ $cur == -* ]]; then
    mapfile -t COMPREPLY < <(compgen -W "$opts" -- "$cur")
    return 0
  fi
  _alta_files
}

complete -F _alta alta-read-merl alta-write-merl alta-read-exr alta-write-exr alta-write-png alta-read-text \
  alta-read-astm alta-read-table alta-read-rgl alta-write-text alta-reparam alta-clip alta-color alta-slice alta-info \
  alta-fit alta-eval alta-compare alta-diff alta-dump alta-interpolate alta-moments alta-albedo \
  alta-export-cpp alta-export-glsl alta-export-matlab
