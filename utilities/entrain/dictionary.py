"""The one reader and writer of OpenFOAM dictionaries: case dictionaries (demProperties,
controlDict, bedGeometry, ...) are read and edited through the stock `foamDictionary`; the same
parser reads the study tools' own control files (studyDict, tradeDict) as text."""
import math
import os
import re
import subprocess
from pathlib import Path

# foamDictionary finds etc/controlDict through this (Debian's OpenFOAM v1912).
FOAM_PROJECT_DIR = "/usr/share/openfoam"


class DictionaryError(Exception):
    """A dictionary that is missing, unreadable, or lacks or mistypes an entry; the message names
    the file and the key."""


def _foam_dictionary(path, *args):
    path = Path(path)
    if not path.is_file():
        raise DictionaryError("%s: file not found" % path)
    env = dict(os.environ)
    env.setdefault("WM_PROJECT_DIR", FOAM_PROJECT_DIR)
    # OpenFOAM prints a warning to stdout, before the dictionary, when PWD is not the working
    # directory (a tool started by another with cwd= set)
    env["PWD"] = os.getcwd()
    try:
        run = subprocess.run(["foamDictionary", *args, str(path)], capture_output=True,
                             text=True, env=env)
    except FileNotFoundError:
        raise DictionaryError("foamDictionary is not installed (utilities/installDependencies "
                              "installs OpenFOAM)") from None
    return run


def _fatal_message(stderr):
    """The one line of OpenFOAM's FATAL ERROR that says what is wrong."""
    lines = [line.strip() for line in stderr.splitlines() if line.strip()]
    for i, line in enumerate(lines):
        if "FATAL" in line and i + 1 < len(lines):
            return lines[i + 1].strip('"')
    return lines[-1] if lines else "foamDictionary failed"


def get(path, key):
    """The value of `key` (slash-scoped: `wind/uStar`) as text."""
    run = _foam_dictionary(path, "-entry", key, "-value")
    if run.returncode != 0:
        message = _fatal_message(run.stderr)
        if "Cannot find entry" in message:
            raise DictionaryError("%s: no entry %s" % (path, key))
        raise DictionaryError("%s: cannot read %s: %s" % (path, key, message))
    # the value is the last line: OpenFOAM may print a warning first
    lines = [line for line in run.stdout.splitlines() if line.strip()]
    return lines[-1].strip() if lines else ""


def get_number(path, key):
    return number(get(path, key), "%s: %s" % (path, key))


def set_entry(path, key, value):
    """Sets (or adds) `key` to `value`, a number or the text of an OpenFOAM value. foamDictionary
    rewrites the whole file, without its comments: edit copies, or only when the value changes."""
    text = ("%.10g" % value) if isinstance(value, float) else str(value)
    run = _foam_dictionary(path, "-entry", key, "-set", text)
    if run.returncode != 0:
        raise DictionaryError("%s: cannot set %s to %s: %s"
                              % (path, key, text, _fatal_message(run.stderr)))


def remove_entry(path, key):
    """Removes `key` (a sub-dictionary or a value) from the dictionary; as set_entry, on copies."""
    run = _foam_dictionary(path, "-entry", key, "-remove")
    if run.returncode != 0:
        raise DictionaryError("%s: cannot remove %s: %s" % (path, key, _fatal_message(run.stderr)))


def set_entries(path, values):
    """Sets several keys, each where the dictionary has it (see `locate`)."""
    entries = read(path)
    for key, value in values.items():
        set_entry(path, locate(entries, key) or key, value)


def read(path):
    """The whole dictionary as nested dicts of strings and lists, as foamDictionary expands it
    (macros and #include resolved)."""
    run = _foam_dictionary(path, "-expand")
    if run.returncode != 0:
        raise DictionaryError("%s: OpenFOAM cannot read it: %s"
                              % (path, _fatal_message(run.stderr)))
    return parse(run.stdout, str(path))


# ------------------------------------------------------------------ the parser


def _tokens(text):
    text = re.sub(r"/\*.*?\*/", " ", text, flags=re.S)
    text = re.sub(r"//[^\n]*", " ", text)
    return re.findall(r'"[^"]*"|[(){};]|[^\s(){};]+', text)


def parse(text, name):
    """The subset of OpenFOAM's syntax that the control files use: `key value;`, `key (list);`
    and `key { ... }`, nested; keys may hold slashes (`numerics/stiffnessScale 1e-2;`, which
    foamDictionary cannot read). Values stay strings; errors name the file."""
    tokens = _tokens(text)

    def need(i):
        if i >= len(tokens):
            raise DictionaryError("%s: unexpected end of file (a missing ';', ')' or '}')" % name)
        return tokens[i]

    def value(i):
        if need(i) == "(":
            items, i = [], i + 1
            while need(i) != ")":
                item, i = value(i)
                items.append(item)
            return items, i + 1
        if tokens[i] == ";":
            raise DictionaryError("%s: a ';' inside a list (a missing ')')" % name)
        if tokens[i] in ")}{":
            raise DictionaryError("%s: unexpected '%s'" % (name, tokens[i]))
        return tokens[i], i + 1

    def block(i, closing):
        entries = {}
        while i < len(tokens) and tokens[i] != closing:
            key = tokens[i]
            if key in "(){};":
                raise DictionaryError("%s: unexpected '%s'" % (name, key))
            i += 1
            if need(i) == "{":
                entries[key], i = block(i + 1, "}")
                need(i)
                i += 1
                continue
            values = []
            while need(i) != ";":
                item, i = value(i)
                values.append(item)
            i += 1
            entries[key] = values[0] if len(values) == 1 else values
        return entries, i

    entries, i = block(0, None)
    if i < len(tokens):
        raise DictionaryError("%s: unexpected '%s'" % (name, tokens[i]))
    entries.pop("FoamFile", None)
    return entries


def lookup(entries, key):
    """The value at a slash-scoped key of parsed entries, or None."""
    node = entries
    for part in key.split("/"):
        if not isinstance(node, dict) or part not in node:
            return None
        node = node[part]
    return node


def locate(entries, key):
    """Where `key` lives in this dictionary, for the two layouts of the model coefficients: a
    flat `contact/friction` is found as `contact/linearSpringDashpotCoeffs/friction` when the
    dictionary has the model's sub-dictionary, and a `.../<model>Coeffs/...` key as the flat one
    when it has not. None when it has neither."""
    if lookup(entries, key) is not None:
        return key
    parts = key.split("/")
    if len(parts) >= 3 and parts[-2].endswith("Coeffs"):
        flat = "/".join(parts[:-2] + parts[-1:])
        return flat if lookup(entries, flat) is not None else None
    if len(parts) >= 2:
        parent = lookup(entries, "/".join(parts[:-1]))
        if isinstance(parent, dict):
            for name, sub in parent.items():
                if name.endswith("Coeffs") and isinstance(sub, dict) and parts[-1] in sub:
                    return "/".join(parts[:-1] + [name, parts[-1]])
    return None


def number(text, what):
    """A finite float from a dictionary value; `what` names the file and key in the error."""
    try:
        v = float(text)
    except (TypeError, ValueError):
        raise DictionaryError("%s: '%s' is not a number" % (what, text)) from None
    if not math.isfinite(v):
        raise DictionaryError("%s: '%s' is not a finite number" % (what, text))
    return v
