"""The key tables of docs/cli.md against the schema (`chute config-keys`): for each key a
table documents, its default and its bounds must be the program's.

    python3 dockeys.py CONFIG_KEYS_OUTPUT DOCS_CLI_MD

Tables and headings are read as test_dockeys.sh reads them (a heading "### `name`" sets the
prefix "name."). A cell may name several keys (`a`, `b`): its default and type cells are then
split at their top-level commas when they have one part per key, else the whole cell is each
key's. What is compared:

- default: the numbers of the documented default are the numbers of the program's, in order
  (to 1e-4 relative: the manual rounds 7.71667 to 7.717); text around them is prose ("the
  variant's", "below the release"), so a default without numbers matches one without;
- bounds: the program's bounds ("> 0", "(0, 10]", "1 .. 1024", the names of an enum) stand in
  the documented type cell ("number in (0, 1e6]", "whole number 1 .. 2^40"), numbers compared
  as numbers; and a type cell that states a numeric bound documents a key that has one.

Prints each difference and exits 1 if there is any.
"""
import re
import sys

NUMBER = re.compile(r"(?<![A-Za-z0-9_.])(?:2\^(\d+)(-1)?|[-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?)(?![A-Za-z0-9_])")
TOKEN = re.compile(r"\.\.|>=|<=|[<>()\[\],]|[A-Za-z0-9_./-]+")


def tokens(text):
    """Words, operators and numbers (as floats) of a cell."""
    text = text.replace("`", "").replace("\\|", "|")
    out = []
    pos = 0
    while pos < len(text):
        m = NUMBER.match(text, pos)
        if m and (pos == 0 or not (text[pos - 1].isalnum() or text[pos - 1] == "_")):
            if m.group(1):
                out.append(float(2 ** int(m.group(1)) - (1 if m.group(2) else 0)))
            else:
                out.append(float(m.group(0)))
            pos = m.end()
            continue
        m = TOKEN.match(text, pos)
        if m:
            out.append(m.group(0))
            pos = m.end()
        else:
            pos += 1
    return out


def numbers(text):
    return [t for t in tokens(text) if isinstance(t, float)]


def same_number(a, b):
    return a == b or abs(a - b) <= 1e-4 * max(abs(a), abs(b))


def same(a, b):
    if isinstance(a, float) and isinstance(b, float):
        return same_number(a, b)
    return a == b


def contains(cell, seq):
    """seq (tokens) stands contiguous in cell (tokens)."""
    return any(all(same(cell[i + j], seq[j]) for j in range(len(seq))) for i in range(len(cell) - len(seq) + 1))


def split_top(text):
    """text split at the commas outside brackets."""
    parts, depth, cur = [], 0, ""
    for c in text:
        if c in "([":
            depth += 1
        elif c in ")]":
            depth -= 1
        if c == "," and depth == 0:
            parts.append(cur)
            cur = ""
        else:
            cur += c
    parts.append(cur)
    return [p.strip() for p in parts]


def bound_tokens(bounds, kind):
    """The tokens a documented type cell must hold for the program's bounds."""
    if kind == "enum":
        return [[t] for t in split_top(bounds)]
    b = re.sub(r"^each ", "", bounds)
    b = re.sub(r", at most \d+$", "", b)
    return [tokens(b)]


def states_bound(cell):
    """The type cell gives a numeric bound: an operator before a number, an interval, a range."""
    t = tokens(cell)
    for i, x in enumerate(t):
        nxt = t[i + 1] if i + 1 < len(t) else None
        if x in (">", ">=", "<", "<=") and isinstance(nxt, float):
            return True
        if x == ".." and isinstance(nxt, float) and i > 0 and isinstance(t[i - 1], float):
            return True
        if x in ("(", "[") and i + 4 < len(t) and isinstance(nxt, float) and t[i + 2] == "," and isinstance(t[i + 3], float) and t[i + 4] in (")", "]"):
            return True
    return False


def main(keys_file, docs_file):
    schema = {}
    for line in open(keys_file, encoding="utf-8"):
        f = line.rstrip("\n").split("\t")
        if len(f) == 5:
            schema[f[0]] = {"type": f[1], "default": f[2], "bounds": f[3]}
    bad = []
    inside = False
    prefix = ""
    cols = None
    for line in open(docs_file, encoding="utf-8"):
        line = line.rstrip("\n")
        if line.startswith("## "):
            inside = line == "## The config file"
            cols = None
            continue
        if not inside:
            continue
        if line.startswith("### "):
            m = re.match(r"^### `([^`]+)`$", line)
            prefix = m.group(1) + "." if m else ""
            cols = None
            continue
        if line.startswith("| key |"):
            cols = [c.strip() for c in re.split(r"(?<!\\)\|", line)[1:-1]]
            continue
        if cols is None or line.startswith("|---"):
            continue
        if not line.startswith("|"):
            cols = None
            continue
        cells = [c.strip() for c in re.split(r"(?<!\\)\|", line)[1:-1]]
        if "type" not in cols or "default" not in cols or len(cells) != len(cols):
            continue
        keys = [prefix + k for k in re.findall(r"`([^`]+)`", cells[0])]
        type_cell, def_cell = cells[cols.index("type")], cells[cols.index("default")]
        types, defs = split_top(type_cell), split_top(def_cell)
        for i, key in enumerate(keys):
            k = schema.get(key)
            if k is None:
                continue  # test_dockeys.sh names it
            t = types[i] if len(types) == len(keys) else type_cell
            d = defs[i] if len(defs) == len(keys) else def_cell
            want, got = numbers(k["default"]), numbers(d)
            if len(want) != len(got) or not all(same_number(a, b) for a, b in zip(want, got)):
                bad.append(f"{key}: default documented as '{d}', the program's is '{k['default']}'")
            if k["bounds"]:
                cell = tokens(type_cell)
                for seq in bound_tokens(k["bounds"], k["type"]):
                    if not contains(cell, seq):
                        bad.append(f"{key}: type documented as '{t}', without the program's bounds '{k['bounds']}'")
                        break
            elif states_bound(t):
                bad.append(f"{key}: type documented as '{t}' with a bound, the program has none")
    for b in bad:
        print(b)
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1], sys.argv[2]))
