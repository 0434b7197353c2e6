#!/usr/bin/env bash
# check_references.sh ROOT: every reference in a comment, doc or script of the tree at ROOT must be
# one that a clone can follow (docs/design.md#reference-check). Prints `file:line: what is wrong` for
# each one that is not, and exits 1 when there is any, 0 when there is none.
#
# What is checked, in every scanned file (tracked files: `git ls-files` when ROOT is a git checkout,
# else every file under ROOT; binary files and the data folders listed in `skipped` are left out):
#   1. forbidden citations: the old architecture text's section numbers, quotes marked by the old
#      seed prefix, issue numbers, and the sibling folder outside the repository (patterns below);
#   2. repository paths: a token that starts with a top-level folder (core/ lab/ tests/ docs/ bench/
#      exercises/ solutions/ scenes/ data/ fuzz/) or is README.md must exist under ROOT. A token
#      preceded by `/`, `.`, a letter, a digit, `_`, `-` or `$` is part of another path (`../data/`,
#      `${dir}/tests/`) and is not a repository path. Placeholders: `<...>` and `NN` stand for any
#      text and any two digits, `*` is a glob; such a token must match at least one path. A token
#      containing `...`, `…` or `{` is an elision and is skipped;
#   3. anchors: `docs/<name>.md#<anchor>`, `README.md#<anchor>`, and markdown links `](<name>.md#<anchor>)`
#      and `](#<anchor>)` relative to the file: the anchor must be an `<a id=...>` (or name=) in the target, or the GitHub slug of
#      one of its headings (lowercase; characters other than letters, digits, spaces, `-` and `_`
#      dropped; spaces to `-`; a repeated heading gets `-1`, `-2`, ...);
#   4. equation citations `(E#`: the number must have its `<a id="e#">` in docs/equations.md.
set -u
export LC_ALL=C.UTF-8

root=${1:?usage: check_references.sh ROOT}
cd "$root" || exit 2

# Data that names no references: images, IES files, fuzz inputs, recorded UI scripts.
# And the self-tests that write broken references on purpose (this check's; the layering check's,
# which names the files of its scratch tree), and the handout's README, whose links are relative to
# the handout's root, where the export puts it (tests/grading/export-handout).
skipped='^(data/|docs/images/|fuzz/regressions/|fuzz/corpus/|fuzz/dictionaries/|tests/repo/check_references_selftest.sh$|tests/architecture/check_layering.sh$|tests/grading/handout/README.md$)|\.(png|ies|jsonl|csv)$'

if [ -e .git ] && git rev-parse --show-toplevel >/dev/null 2>&1; then
    mapfile -t all < <(git ls-files)
else
    mapfile -t all < <(find . -type f -not -path './.git/*' -printf '%P\n' | sort)
fi
candidates=()
for f in "${all[@]}"; do
    [ -f "$f" ] || continue
    [[ $f =~ $skipped ]] && continue
    candidates+=("$f")
done
files=()
[ ${#candidates[@]} -gt 0 ] && mapfile -t files < <(grep -Il . "${candidates[@]}" 2>/dev/null)  # not binary, not empty
[ ${#files[@]} -gt 0 ] || { echo "check_references.sh: no files to scan under $root" >&2; exit 2; }

problems=0
report() { echo "$1: $2"; problems=$((problems + 1)); }

# 1. Forbidden citations. Each pattern is written so that it does not match itself.
forbidden=(
    'DESIGN[ ]section'
    'seed[:]'
    '[Ii]ssues?[ ]#?[0-9]+'
    '[.][.]/shared'
    'research/stack[.]md'
    '\bSTYL[E]\b'
)
for pattern in "${forbidden[@]}"; do
    while IFS= read -r hit; do
        report "${hit%%:*}:$(cut -d: -f2 <<<"$hit")" "cites what a clone does not contain: /$pattern/ (cite an equation of docs/equations.md or an anchor of docs/design.md instead)"
    done < <(grep -nHE -- "$pattern" "${files[@]}" 2>/dev/null | cut -d: -f1,2)
done

# Anchors of a markdown file, one per line (memoised per file).
declare -A anchors_of
load_anchors() {
    local md=$1
    if [ -z "${anchors_of[$md]+set}" ]; then
        anchors_of[$md]=$(
            { grep -oE '<a (id|name)="[^"]+"' "$md" | sed -E 's/.*="([^"]+)"/\1/'
              awk '/^```/ { fence = !fence; next } !fence && /^#+ / { sub(/^#+ +/, ""); sub(/ +#* *$/, ""); print }' "$md" |
                  sed -E 's/<[^>]*>//g; s/.*/\L&/; s/[^[:alnum:] _-]//g; s/ /-/g' |
                  awk '{ n = seen[$0]++; print (n ? $0 "-" n : $0) }'
            } 2>/dev/null)
    fi
}
check_anchor() {  # where target anchor
    local where=$1 target=$2 anchor=$3
    if [ ! -f "$target" ]; then
        report "$where" "links to $target#$anchor, but $target does not exist"
    elif load_anchors "$target"; ! grep -qxF -- "$anchor" <<<"${anchors_of[$target]}"; then
        report "$where" "links to $target#$anchor, but $target has no anchor \"$anchor\""
    fi
}

# 2 and 3. Repository paths, with their anchors.
top='(core|lab|tests|docs|bench|exercises|solutions|scenes|data|fuzz)'
pathre="(^|[^[:alnum:]_./\$-])(${top}/[A-Za-z0-9_./<>*+{}…-]*|README\\.md)(#[A-Za-z0-9_-]+)?"
trailing='[].,:;)>]$'
while IFS= read -r hit; do
    file=${hit%%:*}; rest=${hit#*:}; line=${rest%%:*}; token=${rest#*:}
    [[ $token =~ ^[a-zA-Z] ]] || token=${token:1}   # the boundary character
    anchor=""
    if [[ $token == *"#"* ]]; then anchor=${token#*#}; token=${token%%#*}; fi
    while [[ $token =~ $trailing ]]; do token=${token%?}; done   # sentence punctuation after the path
    where="$file:$line"
    case $token in *...*|*…*|*"{"*|*"}"*) continue ;; esac
    if [[ $token == *"<"* || $token == *"*"* || $token == *NN* || $token == *"["* ]]; then
        glob=$(sed -E 's/<[^>]*>/*/g; s/NN/[0-9][0-9]/g' <<<"$token")
        glob=${glob%/}
        compgen -G "$glob" >/dev/null || report "$where" "names $token, which matches no path in the repository"
        continue
    fi
    if [ ! -e "$token" ]; then
        report "$where" "names $token, which does not exist in the repository"
        continue
    fi
    if [ -n "$anchor" ]; then
        case $token in *.md) check_anchor "$where" "$token" "$anchor" ;; esac
    fi
done < <(grep -noHE -- "$pathre" "${files[@]}" 2>/dev/null)

# 2b. A bare source file name (`<name>.cpp`, `<name>.hpp`, `<name>.cmake`, not preceded by a path, `*`,
# `<` or `>`) must be the name of a file somewhere in the repository.
declare -A basenames
for f in "${all[@]}"; do basenames[${f##*/}]=1; done
barere='(^|[^[:alnum:]_./$*<>-])[A-Za-z0-9_-]+\.(cpp|hpp|cmake)\b'
while IFS= read -r hit; do
    file=${hit%%:*}; rest=${hit#*:}; line=${rest%%:*}; token=${rest#*:}
    [[ $token =~ ^[A-Za-z0-9_-] ]] || token=${token:1}
    [ -n "${basenames[$token]+set}" ] || report "$file:$line" "names $token, but no file of that name exists in the repository"
done < <(grep -noHE -- "$barere" "${files[@]}" 2>/dev/null)

# 3. Relative markdown links with an anchor, in markdown files.
for file in "${files[@]}"; do
    [[ $file == *.md ]] || continue
    dir=$(dirname "$file")
    while IFS= read -r hit; do
        line=${hit%%:*}; link=${hit#*:}; link=${link#](}; link=${link%)}
        target=${link%%#*}; anchor=${link#*#}
        if [ -z "$target" ]; then target=$file
        else
            [[ $target =~ ^[a-z]+: ]] && continue   # http:, mailto:
            target=$(realpath -m --relative-to=. "$dir/$target")
        fi
        check_anchor "$file:$line" "$target" "$anchor"
    done < <(grep -noE '\]\([^ )#]*#[A-Za-z0-9_-]+\)' "$file")
done

# 3b. Relative markdown links and images without an anchor, in markdown files: the target must exist.
for file in "${files[@]}"; do
    [[ $file == *.md ]] || continue
    dir=$(dirname "$file")
    while IFS= read -r hit; do
        line=${hit%%:*}; link=${hit#*:}; link=${link#](}; link=${link%)}
        [[ $link =~ ^[a-z]+: || $link == /* ]] && continue   # http:, mailto:, absolute
        [ -e "$dir/$link" ] || report "$file:$line" "links to $link, which does not exist (relative to $dir/)"
    done < <(grep -noE '\]\([^ )#<>]+\)' "$file")
done

# 4. Equation numbers.
if [ -f docs/equations.md ]; then
    defined=$(grep -oE '<a id="e[0-9]+"' docs/equations.md | grep -oE '[0-9]+')
    while IFS= read -r hit; do
        where=$(cut -d: -f1,2 <<<"$hit"); number=${hit##*E}
        grep -qx -- "$number" <<<"$defined" || report "$where" "cites (E$number), which docs/equations.md does not define"
    done < <(grep -noHE '\(E[0-9]+' "${files[@]}" 2>/dev/null)
else
    report "docs/equations.md" "missing: equation citations (E#) cannot be checked"
fi

if [ "$problems" -gt 0 ]; then
    echo "check_references.sh: $problems reference(s) a clone cannot follow"
    exit 1
fi
echo "check_references.sh: ${#files[@]} files, every reference resolves"
