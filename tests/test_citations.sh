#!/bin/sh
# test_citations.sh BUILD - the project cites only what it holds.
#  - No file of the tree (git's tracked and untracked-not-ignored files, or
#    every file outside build/ without git) names a document kept outside
#    it: the old conventions page, a shared directory, the COSMOS text by
#    its file name, or its sections as "seed" and a section sign.  The
#    COSMOS document is cited by title, author and date, and restated in
#    docs/algorithm.md.
#  - Every page of docs/ a file names exists, and every section it cites as
#    "docs/conventions.md §N" or "docs/algorithm.md §N.M" is a heading
#    there; "COSMOS §0.x" names one of the three sections the document has.
#  - The scanner finds each forbidden form when one is planted (so that a
#    clean result means something), and LICENSE is the Apache-2.0 text.
# The forbidden strings are built from pieces so that this file does not
# hold them.
set -u
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
: >"$tmp/tally"
ok() { echo ok >>"$tmp/tally"; }
no() { echo no >>"$tmp/tally"; echo "FAIL $*"; }

if git rev-parse --is-inside-work-tree >/dev/null 2>&1; then
    git ls-files -co --exclude-standard >"$tmp/files"
else
    find . -path ./build -prune -o -path ./.git -prune -o -type f -print \
        | sed 's|^\./||' >"$tmp/files"
fi
# only files that exist (a deleted tracked file is still listed)
while IFS= read -r f; do [ -f "$f" ] && printf '%s\n' "$f"; done <"$tmp/files" >"$tmp/list"
echo "files scanned: $(wc -l <"$tmp/list")"

conv="CONVENTIONS"".md"
forbidden="$conv
../""shared
/work/""shared
seeds/""000_
seed ""§"

# scan FILELIST: prints "file:line: text" for each forbidden form
scan() {
    printf '%s\n' "$forbidden" >"$tmp/pats"
    while IFS= read -r f; do
        grep -I -n -F -f "$tmp/pats" -- "$f" 2>/dev/null | sed "s|^|$f:|"
    done <"$1"
}

# --- the scanner finds what it looks for -----------------------------------
n=0
printf '%s\n' "$forbidden" | while IFS= read -r p; do
    printf 'a line\nsee %s here\n' "$p" >"$tmp/planted.txt"
    printf '%s\n' "$tmp/planted.txt" >"$tmp/plist"
    if scan "$tmp/plist" | grep -q ':2:'; then echo ok >>"$tmp/tally"
    else echo no >>"$tmp/tally"; echo "FAIL the scanner misses a planted '$p'"; fi
done
n=$(printf '%s\n' "$forbidden" | wc -l)
echo "scanner: each of the $n forbidden forms planted in a file, each found"

# --- the tree -------------------------------------------------------------
scan "$tmp/list" >"$tmp/hits"
if [ ! -s "$tmp/hits" ]; then ok
else no "$(wc -l <"$tmp/hits") citations of documents the project does not hold:"
     head -n 40 "$tmp/hits"; fi

# --- every cited docs page and section exists ------------------------------
while IFS= read -r f; do
    grep -I -o -E 'docs/[A-Za-z0-9_-]+\.md( §[0-9]+(\.[0-9]+)?)?' -- "$f" 2>/dev/null \
        | sed "s|^|$f: |"
done <"$tmp/list" | sort -u >"$tmp/refs"
pages=0; sects=0
while IFS= read -r line; do
    f=${line%%: *}; ref=${line#*: }
    doc=${ref%% §*}
    if [ ! -f "$doc" ]; then no "$f cites $doc, which the tree does not hold"; continue; fi
    pages=$((pages + 1))
    case $ref in
    *§*)
        sec=${ref#*§}
        sects=$((sects + 1))
        if grep -q -E "^#+ ${sec}\\.? " "$doc"; then ok
        else no "$f cites $ref: $doc has no heading $sec"; fi ;;
    *) ok ;;
    esac
done <"$tmp/refs"
echo "docs references: $pages (file, page) pairs, $sects with a section, all present"

while IFS= read -r f; do
    grep -I -o -E 'COSMOS §[0-9.]+[0-9]' -- "$f" 2>/dev/null | sed "s|^|$f: |"
done <"$tmp/list" | sort -u >"$tmp/cosmos"
c=0
while IFS= read -r line; do
    c=$((c + 1))
    case ${line#*§} in
    0.1|0.2|0.3) ok ;;
    *) no "$line: the COSMOS document has sections 0.1, 0.2 and 0.3 only" ;;
    esac
done <"$tmp/cosmos"
echo "COSMOS section citations: $c, each 0.1, 0.2 or 0.3"

# the full citation is where the short one is explained
for d in docs/conventions.md docs/algorithm.md; do
    tr '\n' ' ' <"$d" | tr -s ' ' >"$tmp/joined"
    if grep -q '"Orbit and Attitude Propagation Algorithms", E. J. Pilger, 2015' "$tmp/joined"; then ok
    else no "$d does not cite the COSMOS document by title, author and date"; fi
done

# --- LICENSE ---------------------------------------------------------------
if [ -f LICENSE ] && grep -q 'Apache License' LICENSE && grep -q 'Version 2.0, January 2004' LICENSE \
   && grep -q 'END OF TERMS AND CONDITIONS' LICENSE; then ok
else no "LICENSE is not the Apache-2.0 text"; fi
if [ -f /usr/share/common-licenses/Apache-2.0 ]; then
    if cmp -s LICENSE /usr/share/common-licenses/Apache-2.0; then ok
    else no "LICENSE differs from /usr/share/common-licenses/Apache-2.0"; fi
fi
if grep -q 'LICENSE' README.md; then ok; else no "README.md does not name the licence"; fi

p=$(grep -c '^ok$' "$tmp/tally"); f=$(grep -c '^no$' "$tmp/tally")
echo "$p passed, $f failed"
[ "$f" -eq 0 ]
