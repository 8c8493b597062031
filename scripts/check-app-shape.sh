#!/usr/bin/env bash
# The shape rules of app/ (docs/architecture.md): no source file over 400 lines, no function over
# 80 lines, no environment-variable switches in the product, and each room includes only the rooms
# it may. Exit 1 listing every breach.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
cd "$root"
status=0
files=$(find app -name '*.cpp' -o -name '*.h' | sort)

for f in $files; do
  n=$(wc -l <"$f")
  if [ "$n" -gt 400 ]; then echo "$f: $n lines (over 400)"; status=1; fi
done

# A function body: from a line that ends a signature with '{' (a ')' before it, at most 'const',
# 'override', 'noexcept', 'final' or '-> T' between) to the line whose '}' closes it. Lambdas and
# nested blocks count toward the function that holds them.
for f in $files; do
  awk -v file="$f" '
    function count(s, c,   t) { t = s; return gsub(c, "", t) }
    {
      line = $0
      sub(/\/\/.*/, "", line)                       # comments
      gsub(/"([^"\\]|\\.)*"/, "\"\"", line)           # string literals
      gsub(/'"'"'([^'"'"'\\]|\\.)*'"'"'/, "0", line)  # char literals
      if (!in_fn && line ~ /\)[ a-z&>:_<,0-9-]*\{[ ]*$/ && line !~ /^[ ]*(if|for|while|switch|else|do|catch)\b/ &&
          line !~ /[=,(][ ]*\[[^]]*\][^{]*\{[ ]*$/ && line !~ /^[ ]*(\}|\[)/) {
        in_fn = 1; start = NR; depth = 0; name = $0
      }
      if (in_fn) {
        depth += count(line, "{") - count(line, "}")
        if (depth <= 0) {
          if (NR - start + 1 > 80) { printf "%s:%d: function of %d lines (over 80): %s\n", file, start, NR - start + 1, name; bad = 1 }
          in_fn = 0
        }
      }
    }
    END { exit bad }' "$f" || status=1
done

if grep -rn "getenv" app planner sim vehicles worlds render common --include=*.cpp --include=*.h; then
  echo "environment-variable switches (above) are not allowed in the product"; status=1
fi

# Which room may include which (the CMake targets enforce it too; this names the line).
allowed() {  # room -> rooms it may include
  case "$1" in
    harness) echo "harness" ;;
    records) echo "harness records" ;;
    film) echo "harness film" ;;
    sweep) echo "harness records sweep" ;;
    cli) echo "harness records film sweep" ;;
  esac
}
for room in harness records film sweep cli; do
  ok=$(allowed "$room")
  while IFS= read -r hit; do
    included=$(sed -E 's|.*"fpas/app/([a-z]+)/.*|\1|' <<<"$hit")
    if ! grep -qw "$included" <<<"$ok"; then echo "$hit: room '$room' may not include '$included'"; status=1; fi
  done < <(grep -rn '#include "fpas/app/' "app/$room" || true)
done
exit $status
