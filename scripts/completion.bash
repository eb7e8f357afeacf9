# bash completion for odesim; installed as share/bash-completion/completions/odesim.
# Nothing is listed here by hand: the subcommands and each one's flags are read from the --help of the
# odesim being completed, the method names from its `odesim methods`, the scenario names from the
# scenarios installed beside it. Needs nothing from the bash-completion package.

# _odesim_help_words HELP SECTION: the subcommand names (SECTION "Subcommands") or the flags
# (SECTION "Options") that CLI11's --help text HELP lists.
_odesim_help_words() {
    local line in_section=0
    while IFS= read -r line; do
        case $line in
            "$2:") in_section=1 ;;
            "") in_section=0 ;;
            "  "*)
                if [ "$in_section" = 1 ]; then
                    line=${line#  }
                    line=${line%%  *}  # the first column: names, then the value's type
                    line=${line%% *}
                    printf '%s\n' ${line//,/ }
                fi
                ;;
        esac
    done <<<"$1"
}

# _odesim_scenarios ODESIM [SCENE]: the names --config accepts without a path, from the folders odesim
# searches; with SCENE, only the scenarios of that scene (their [SCENE] section).
_odesim_scenarios() {
    local bin f
    bin=$(command -v "$1") || return 0
    bin=$(readlink -f "$bin")
    for f in "${bin%/*}/../share/odesim/scenarios/"*.toml "${bin%/*}/scenarios/"*.toml; do
        [ -f "$f" ] || continue
        [ -z "${2:-}" ] || grep -qxF "[$2]" "$f" || continue
        f=${f##*/}
        printf '%s\n' "${f%.toml}"
    done
}

# _odesim_choices HELP FLAG: the values of a choice flag, from its --help line ("--arc TEXT:{low,high,both}").
_odesim_choices() {
    local line
    line=$(grep -E -- "^  (-[a-z],)?$2 " <<<"$1" | head -n 1)
    [[ $line =~ \{([^}]*)\} ]] && printf '%s\n' ${BASH_REMATCH[1]//,/ }
}

_odesim() {
    local cur=${COMP_WORDS[COMP_CWORD]} prev=
    [ "$COMP_CWORD" -gt 0 ] && prev=${COMP_WORDS[COMP_CWORD - 1]}
    local odesim=${COMP_WORDS[0]} command=() help i word
    help=$("$odesim" --help 2>/dev/null) || return 0
    # The subcommand path typed so far (e.g. "sweep cannon"): each word that the level before lists.
    for ((i = 1; i < COMP_CWORD; i++)); do
        word=${COMP_WORDS[i]}
        if [[ $word != -* ]] && _odesim_help_words "$help" Subcommands | grep -qxF -- "$word"; then
            command+=("$word")
            help=$("$odesim" "${command[@]}" --help 2>/dev/null) || return 0
        fi
    done
    COMPREPLY=()
    case $prev in
        --method | --methods | --map | --region)
            # a method name (after the last comma of a list, none of those listed before it; `all` first
            # for --methods), and the tableau files that match; --region takes the methods with an R(z)
            local head= names listed
            [[ $cur == *,* ]] && head=${cur%,*},
            if [ "$prev" = --region ]; then
                names=$("$odesim" methods 2>/dev/null | awk -F, 'NR > 1 && $5 == "false" { print $1 }')
            else
                names=$("$odesim" methods 2>/dev/null | tail -n +2 | cut -d, -f1)
            fi
            [ "$prev" = --methods ] && [ -z "$head" ] && names="all $names"
            listed=" ${head//,/ } "
            names=$(for word in $names; do [[ $listed == *" $word "* ]] || echo "$word"; done)
            mapfile -t COMPREPLY < <(compgen -W "$names" -P "$head" -- "${cur##*,}")
            mapfile -t -O "${#COMPREPLY[@]}" COMPREPLY < <(compgen -f -X '!*.toml' -P "$head" -- "${cur##*,}")
            if [[ ${cur##*,} == */* ]] || [ ${#COMPREPLY[@]} -eq 0 ]; then
                mapfile -t -O "${#COMPREPLY[@]}" COMPREPLY < <(compgen -d -S / -P "$head" -- "${cur##*,}")
                compopt -o nospace 2>/dev/null
            fi
            return 0
            ;;
        --config)
            # an installed scenario's name (of the scene typed, when there is one), else a scenario file
            local scene= all
            all=$(_odesim_scenarios "$odesim")
            for word in "${command[@]}"; do
                [ -n "$(_odesim_scenarios "$odesim" "$word")" ] && scene=$word
            done
            [ -n "$scene" ] && all=$(_odesim_scenarios "$odesim" "$scene")
            mapfile -t COMPREPLY < <(compgen -W "$all" -- "$cur")
            if [[ $cur == */* ]] || [ ${#COMPREPLY[@]} -eq 0 ]; then
                mapfile -t -O "${#COMPREPLY[@]}" COMPREPLY < <(compgen -f -X '!*.toml' -- "$cur")
                mapfile -t -O "${#COMPREPLY[@]}" COMPREPLY < <(compgen -d -S / -- "$cur")
                compopt -o nospace 2>/dev/null
            fi
            return 0
            ;;
        -o | --output | --summary | --check)
            mapfile -t COMPREPLY < <(compgen -f -- "$cur")
            return 0
            ;;
        -*)
            # a choice flag's values (--arc, --solve): from its --help line
            local choices
            choices=$(_odesim_choices "$help" "$prev")
            if [ -n "$choices" ]; then
                mapfile -t COMPREPLY < <(compgen -W "$choices" -- "$cur")
                return 0
            fi
            ;;
    esac
    if [[ $cur == -* ]]; then
        mapfile -t COMPREPLY < <(compgen -W "$(_odesim_help_words "$help" Options)" -- "$cur")
    else
        mapfile -t COMPREPLY < <(compgen -W "$(_odesim_help_words "$help" Subcommands)" -- "$cur")
    fi
}

complete -F _odesim odesim
