#!/usr/bin/env bash
# Checks that every tracked C++ and proto source matches .clang-format,
# with Debian 12's clang-format-14 (the version the tree is formatted with:
# other versions format some constructs differently). Lists the files that
# differ and exits 1 if there is one (2 if it cannot check).
#
#   bash deploy/check-format.sh         # check the whole tree
#   bash deploy/check-format.sh FILE... # only these (paths from the root)
#
# To fix a file: clang-format-14 -i FILE.
set -euo pipefail
cd "$(dirname "$0")/.."

readonly CLANG_FORMAT="${CLANG_FORMAT:-clang-format-14}"
if ! command -v "${CLANG_FORMAT}" > /dev/null; then
  echo "check-format: ${CLANG_FORMAT} not found (apt-get install" \
    "clang-format-14)" >&2
  exit 2
fi

if [[ $# -gt 0 ]]; then
  files=("$@")
else
  mapfile -t files < <(git ls-files '*.cc' '*.h' '*.proto')
fi
if [[ ${#files[@]} -eq 0 ]]; then
  echo "check-format: no files to check" >&2
  exit 2
fi

differ=()
for f in "${files[@]}"; do
  if ! "${CLANG_FORMAT}" --style=file --dry-run -Werror "$f" \
      > /dev/null 2>&1; then
    differ+=("$f")
  fi
done
if [[ ${#differ[@]} -eq 0 ]]; then
  echo "check-format: ${#files[@]} files match .clang-format"
  exit 0
fi
printf '%s\n' "${differ[@]}"
echo "check-format: ${#differ[@]} of ${#files[@]} files differ from" \
  ".clang-format; see with ${CLANG_FORMAT} FILE | diff FILE -, fix with" \
  "${CLANG_FORMAT} -i FILE" >&2
exit 1
