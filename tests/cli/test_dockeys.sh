# docs/cli.md documents exactly the keys of the config schema (`chute config-keys`): every
# key of the schema is in a key table of the manual, and every key the manual lists exists,
# with the program's default and bounds (dockeys.py: numbers compared as numbers).
# In "## The config file", a table whose header starts with "| key |" lists keys in
# backticks in its first column (several per cell allowed), relative to the section: a
# heading that is just "### `name`" sets the prefix "name." and documents the key "name"
# itself; other headings have no prefix.
. "$(dirname "$0")/lib.sh"

run 0 "$CHUTE" config-keys
cut -f1 out.txt | sort -u > schema.txt
[ "$(wc -l < schema.txt)" -ge 80 ] || fail "config-keys lists only $(wc -l < schema.txt) keys"
awk -F'\t' 'NF != 5 { print "line " NR ": " NF " fields: " $0; bad = 1 } END { exit bad }' out.txt ||
    fail "config-keys lines are not key<TAB>type<TAB>default<TAB>bounds<TAB>description"

awk '
/^## / { inside = ($0 == "## The config file"); next }
!inside { next }
/^### / {
    prefix = ""
    if ($0 ~ /^### `[^`]+`$/) { prefix = substr($0, 6, length($0) - 6); print prefix }
    table = 0
    next
}
/^\| key \|/ { table = 1; next }
table && /^\|---/ { next }
table && /^\|/ {
    cell = $0
    sub(/^\| */, "", cell)
    sub(/ *\|.*$/, "", cell)
    while (match(cell, /`[^`]+`/)) {
        key = substr(cell, RSTART + 1, RLENGTH - 2)
        print (prefix == "" ? key : prefix "." key)
        cell = substr(cell, RSTART + RLENGTH)
    }
    next
}
{ table = 0 }
' "$SRC/docs/cli.md" | sort -u > documented.txt
[ "$(wc -l < documented.txt)" -ge 80 ] || fail "docs/cli.md key tables list only $(wc -l < documented.txt) keys"

missing=$(comm -23 schema.txt documented.txt)
extra=$(comm -13 schema.txt documented.txt)
[ -z "$missing" ] || fail "keys of the schema not documented in docs/cli.md: $(echo $missing)"
[ -z "$extra" ] || fail "keys documented in docs/cli.md that the schema does not have: $(echo $extra)"
# The defaults and bounds of the tables (needs python3, as the Python package's tests do).
if command -v python3 > /dev/null 2>&1; then
    python3 "$SRC/tests/cli/dockeys.py" out.txt "$SRC/docs/cli.md" > differ.txt ||
        fail "docs/cli.md key tables differ from chute config-keys: $(cat differ.txt)"
    # The check itself sees a wrong default and a wrong bound.
    sed 's/^| `mass_kg` | number > 0 | 15 |/| `mass_kg` | number >= 0 | 16 |/' "$SRC/docs/cli.md" > wrong.md
    if python3 "$SRC/tests/cli/dockeys.py" out.txt wrong.md > differ.txt; then fail "dockeys.py passed a wrong default"; fi
    grep -q "canopy.mass_kg: default documented as '16'" differ.txt || fail "dockeys.py: $(cat differ.txt)"
    grep -q "canopy.mass_kg: type documented as 'number >= 0'" differ.txt || fail "dockeys.py: $(cat differ.txt)"
else
    echo "cli_dockeys: no python3: the defaults and bounds of docs/cli.md are not checked"
fi
echo "cli_dockeys: ok ($(wc -l < schema.txt) keys)"
