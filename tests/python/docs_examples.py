"""Runs the Python examples of docs/python.md, in order, in one namespace, as a reader would.

usage: python docs_examples.py DOCS_PYTHON_MD EXAMPLES_DIR

Run in an empty working directory (the wheel test runs it there with the wheel installed in
a fresh virtual environment): the config examples' "case.yaml" is examples/quick.yaml copied
there. Every ```python block runs except the transcripts of an interactive session (blocks
that start with ">>>", which show an error on purpose); a block that needs an optional
module that is not installed (matplotlib, pandas, xarray), or libchute_config where the
build has none, is skipped, saying so. The
changes to the text: the first example's 1000 samples of a 1000 m drop (about 40 s on two
cores) become 100 and the planning example's 200 become 40, to keep the test short; the substitution must apply, so an edited
example makes this test fail rather than run something else. Exits non-zero with the block
and its traceback when a block fails.
"""
import importlib.util
import os
import re
import shutil
import sys
import traceback

SUBSTITUTIONS = {"mc.samples, mc.seed = 1000, 1": "mc.samples, mc.seed = 100, 1",
                 # the planning example's 6-DOF airdrop runs (a run, two convergence runs, the
                 # CARP's runs): 200 samples each in the text, 40 here
                 'set={"samples": 200}': 'set={"samples": 40}',
                 'set={"samples": 200, "release.position_m"': 'set={"samples": 40, "release.position_m"'}
OPTIONAL = {"matplotlib": "matplotlib", "to_pandas": "pandas", "to_xarray": "xarray"}


def blocks(text):
    return [m.group(1) for m in re.finditer(r"^```python\n(.*?)^```", text, re.S | re.M)]


def main():
    docs, examples = sys.argv[1:3]
    shutil.copy(os.path.join(examples, "quick.yaml"), "case.yaml")
    # the planning examples read examples/airdrop-dz.yaml, as from the source tree's top
    os.makedirs("examples", exist_ok=True)
    shutil.copy(os.path.join(examples, "airdrop-dz.yaml"), os.path.join("examples", "airdrop-dz.yaml"))
    text = open(docs, encoding="utf-8").read()
    for old, new in SUBSTITUTIONS.items():
        if old not in text:
            print(f"docs_examples: {docs} no longer has {old!r}: update SUBSTITUTIONS")
            return 1
        text = text.replace(old, new)
    ns = {"__name__": "__docs__"}
    ran = skipped = 0
    for k, code in enumerate(blocks(text), 1):
        first = code.lstrip().splitlines()[0] if code.strip() else ""
        if first.startswith(">>>"):
            continue
        missing = [mod for key, mod in OPTIONAL.items() if key in code and importlib.util.find_spec(mod) is None]
        if "load_config" in code:
            from chute import config
            if not config.available():
                missing.append("libchute_config")
        if missing:
            print(f"block {k}: skipped, needs {', '.join(missing)}")
            skipped += 1
            continue
        try:
            exec(compile("import chute\n" + code, f"{docs} python block {k}", "exec"), ns)
        except BaseException:
            print(f"block {k} failed:\n{code}")
            traceback.print_exc()
            return 1
        print(f"block {k}: ok ({first[:60]})")
        ran += 1
    print(f"docs/python.md examples: {ran} blocks ran, {skipped} skipped")
    return 0 if ran else 1


if __name__ == "__main__":
    sys.exit(main())
