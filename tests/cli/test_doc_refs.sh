#!/usr/bin/env bash
# The repository is self-contained: every "model.md §N" reference names a section heading of
# docs/model.md, and no file cites documents or trackers that are not in the repository.
# Usage: bash test_doc_refs.sh <path-to-lash> <source-dir>   (the lash binary is not used)
set -u
SRC="${2:?usage: test_doc_refs.sh <lash> <source-dir>}"
MODEL="$SRC/docs/model.md"
fail=0

if [ ! -f "$MODEL" ]; then
  echo "FAIL docs/model.md is missing"
  exit 1
fi

# The files of the tree: tracked and untracked-but-not-ignored files in a git checkout (so build
# directories are skipped), every file but .git, build* and out otherwise.
list_files() {
  if git -C "$SRC" rev-parse --is-inside-work-tree >/dev/null 2>&1; then
    (cd "$SRC" && git ls-files -z --cached --others --exclude-standard | xargs -0 -r -n 200 ls -d 2>/dev/null)
  else
    (cd "$SRC" && find . -path ./.git -prune -o -path './build*' -prune -o -path ./out -prune -o -type f -print |
      sed 's|^\./||')
  fi
}
FILES=$(mktemp)
trap 'rm -f "$FILES"' EXIT
list_files >"$FILES"
if [ ! -s "$FILES" ]; then
  echo "FAIL no files found under $SRC"
  exit 1
fi
# grep over the listed (text) files, paths relative to the source dir.
tree_grep() { (cd "$SRC" && tr '\n' '\0' <"$FILES" | xargs -0 -r grep -InE "$@" --); }

# 1. Every "model.md §N" names a heading "## N ..." (any level) of docs/model.md.
headings=$(grep -oE '^#+ [0-9]+(\.[0-9]+)* ' "$MODEL" | awk '{print $2}' | sort -u)
refs=$(tree_grep -o 'model\.md §[0-9]+(\.[0-9]+)*' | sed 's/.*model\.md §//' | sort -u)
nrefs=$(printf '%s\n' "$refs" | grep -c . || true)
missing=0
for r in $refs; do
  if ! printf '%s\n' "$headings" | grep -qxF "$r"; then
    echo "FAIL model.md §$r is referenced but docs/model.md has no section $r:"
    tree_grep "model\\.md §${r//./\\.}([^0-9.]|\\.[^0-9]|$)" | head -5
    missing=1
  fi
done
if [ "$missing" = 0 ]; then
  echo "ok   $nrefs distinct model.md § references, all sections exist"
else
  fail=1
fi

# 2. No citation of the internal specification the equations were first collected in (the word in
#    capitals: "<word> §x", "<word>.md", a "<word>" column), nor of tracker issue numbers.
#    (The patterns are assembled so that this file does not match itself.)
S="SP""EC"
bad=$(tree_grep "\\b${S}\\b|[Ii]ssue #?[0-9]+" || true)
if [ -n "$bad" ]; then
  echo "FAIL references to ${S}.md / ${S} § / issue numbers (cite docs/model.md or the paper's equations):"
  printf '%s\n' "$bad" | head -20
  fail=1
else
  echo "ok   no ${S} § / ${S}.md / issue-number references"
fi

exit $fail
