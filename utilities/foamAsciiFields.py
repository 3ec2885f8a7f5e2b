"""Reading and writing the few pieces of OpenFOAM ASCII files that the channel-flow scripts need:
flat dictionaries of `key value;` entries (constant/bedGeometry), internal fields and a patch's
value of volume fields, and replacing an internal field by a nonuniform list.
Only ASCII, uncompressed files (writeFormat ascii in system/controlDict).
"""
import re
from pathlib import Path

_BLOCK_COMMENT = re.compile(r"/\*.*?\*/", re.S)
_LINE_COMMENT = re.compile(r"//[^\n]*")


class FoamFileError(Exception):
    """A file that is missing, or lacks or mistypes an entry; the message names the file and key."""


def strip_comments(text):
    return _LINE_COMMENT.sub("", _BLOCK_COMMENT.sub("", text))


def read_flat_dict(path, required):
    """Top-level `key number;` entries of an OpenFOAM dictionary as floats.

    Sub-dictionaries (FoamFile) are skipped. Every key of `required` must be present and numeric.
    """
    path = Path(path)
    if not path.is_file():
        raise FoamFileError("%s: file not found" % path)
    text = strip_comments(path.read_text())
    depth, top = 0, []
    for ch in text:  # keep only what lies outside sub-dictionaries, and their names
        if ch == "{":
            if depth == 0:
                top = list(re.sub(r"[A-Za-z_][\w.]*\s*$", "", "".join(top))) + [";"]
            depth += 1
        elif ch == "}":
            depth -= 1
        elif depth == 0:
            top.append(ch)
    entries = {}
    for statement in "".join(top).split(";"):
        words = statement.split(None, 1)
        if len(words) == 2:
            entries[words[0]] = words[1].strip()
    values = {}
    for key in required:
        if key not in entries:
            raise FoamFileError("%s: missing entry '%s' (needed: %s)" % (path, key, ", ".join(required)))
        try:
            values[key] = float(entries[key])
        except ValueError:
            raise FoamFileError("%s: entry '%s' is '%s', a number is needed" % (path, key, entries[key]))
    return values


def set_flat_entry(path, key, value, comment=""):
    """Sets `key value;` at the top level of a dictionary file, keeping the rest of the file."""
    path = Path(path)
    text = path.read_text()
    line = "%-15s %s;%s" % (key, value, ("         // " + comment) if comment else "")
    pattern = re.compile(r"^%s\s+[^;\n]*;[^\n]*$" % re.escape(key), re.M)
    if pattern.search(text):
        text = pattern.sub(line, text, count=1)
    else:
        end = text.rfind("// *****")
        text = (text[:end] + line + "\n\n" + text[end:]) if end >= 0 else text + "\n" + line + "\n"
    path.write_text(text)


def _parse_list(body, n, ncomp):
    if ncomp == 1:
        numbers = [float(t) for t in body.split()]
    else:
        numbers = [float(t) for t in body.replace("(", " ").replace(")", " ").split()]
    if len(numbers) != n * ncomp:
        raise FoamFileError("list of %d entries holds %d numbers" % (n, len(numbers)))
    if ncomp == 1:
        return numbers
    return [tuple(numbers[i * ncomp:(i + 1) * ncomp]) for i in range(n)]


def _value_after(text, start, path, what):
    """Parses `uniform X;` or `nonuniform List<T> N (...);` starting at text[start]."""
    m = re.compile(r"\s*(uniform|nonuniform)\s+").match(text, start)
    if not m:
        raise FoamFileError("%s: cannot read %s" % (path, what))
    pos = m.end()
    if m.group(1) == "uniform":
        v = re.compile(r"(\([^)]*\)|[^;\s]+)\s*;").match(text, pos)
        tokens = v.group(1).strip("()").split()
        numbers = [float(t) for t in tokens]
        return ("uniform", numbers[0] if len(numbers) == 1 else tuple(numbers))
    h = re.compile(r"List<(\w+)>\s*(\d+)\s*\(").match(text, pos)
    if not h:
        raise FoamFileError("%s: cannot read the list of %s" % (path, what))
    ncomp = {"scalar": 1, "vector": 3}.get(h.group(1))
    if ncomp is None:
        raise FoamFileError("%s: list type %s not supported" % (path, h.group(1)))
    n = int(h.group(2))
    end = _matching(text, h.end() - 1)
    return ("nonuniform", _parse_list(text[h.end():end], n, ncomp))


def _matching(text, open_pos):
    depth = 0
    for i in range(open_pos, len(text)):
        if text[i] == "(":
            depth += 1
        elif text[i] == ")":
            depth -= 1
            if depth == 0:
                return i
    raise FoamFileError("unbalanced parentheses")


def read_internal_field(path, ncells=None):
    """The internal field of a volScalarField / volVectorField as a list (a uniform field expanded
    to ncells entries when ncells is given)."""
    path = Path(path)
    if not path.is_file():
        raise FoamFileError("%s: file not found" % path)
    text = path.read_text()
    m = re.search(r"^internalField\b", text, re.M)
    if not m:
        raise FoamFileError("%s: no internalField" % path)
    kind, value = _value_after(text, m.end(), path, "internalField")
    if kind == "uniform":
        if ncells is None:
            raise FoamFileError("%s: uniform internalField, the cell count is needed" % path)
        return [value] * ncells
    return value


def read_patch_value(path, patch, nfaces=None):
    """The `value` entry of one patch of a volume field, as a list of face values."""
    path = Path(path)
    text = path.read_text()
    b = re.search(r"^boundaryField\b", text, re.M)
    p = re.compile(r"^\s*%s\s*\{" % re.escape(patch), re.M).search(text, b.end() if b else 0)
    if not p:
        raise FoamFileError("%s: no patch '%s' in boundaryField" % (path, patch))
    close = _matching(text.replace("{", "(").replace("}", ")"), p.end() - 1)
    v = re.compile(r"^\s*value\b", re.M).search(text, p.end(), close)
    if not v:
        raise FoamFileError("%s: patch '%s' has no value entry" % (path, patch))
    kind, value = _value_after(text, v.end(), path, "%s value" % patch)
    if kind == "uniform":
        return [value] * (nfaces or 1)
    return value


def replace_internal_field(path, values):
    """Writes `values` (floats or 3-tuples, one per cell) as the file's internalField."""
    path = Path(path)
    text = path.read_text()
    if isinstance(values[0], tuple):
        kind = "vector"
        body = "\n".join("(%.8g %.8g %.8g)" % v for v in values)
    else:
        kind = "scalar"
        body = "\n".join("%.8g" % v for v in values)
    new = "internalField   nonuniform List<%s>\n%d\n(\n%s\n)\n;" % (kind, len(values), body)
    pattern = re.compile(r"^internalField\b[^;]*;", re.M)
    if not pattern.search(text):
        raise FoamFileError("%s: no internalField to replace" % path)
    path.write_text(pattern.sub(lambda _: new, text, count=1))
