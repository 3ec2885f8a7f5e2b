"""Volume fields in OpenFOAM's ASCII format (writeFormat ascii, uncompressed): reading an
internal field and a patch's value as lists, and replacing an internal field by a nonuniform list,
which is too long to pass to foamDictionary on a command line. Dictionaries: entrain.dictionary."""
import re
from pathlib import Path


class FieldError(Exception):
    """A file that is missing, or lacks or mistypes an entry; the message names the file and key."""


def _parse_list(body, n, ncomp):
    if ncomp == 1:
        numbers = [float(t) for t in body.split()]
    else:
        numbers = [float(t) for t in body.replace("(", " ").replace(")", " ").split()]
    if len(numbers) != n * ncomp:
        raise FieldError("list of %d entries holds %d numbers" % (n, len(numbers)))
    if ncomp == 1:
        return numbers
    return [tuple(numbers[i * ncomp:(i + 1) * ncomp]) for i in range(n)]


def _value_after(text, start, path, what):
    """Parses `uniform X;` or `nonuniform List<T> N (...);` starting at text[start]."""
    m = re.compile(r"\s*(uniform|nonuniform)\s+").match(text, start)
    if not m:
        raise FieldError("%s: cannot read %s" % (path, what))
    pos = m.end()
    if m.group(1) == "uniform":
        v = re.compile(r"(\([^)]*\)|[^;\s]+)\s*;").match(text, pos)
        tokens = v.group(1).strip("()").split()
        numbers = [float(t) for t in tokens]
        return ("uniform", numbers[0] if len(numbers) == 1 else tuple(numbers))
    h = re.compile(r"List<(\w+)>\s*(\d+)\s*\(").match(text, pos)
    if not h:
        raise FieldError("%s: cannot read the list of %s" % (path, what))
    ncomp = {"scalar": 1, "vector": 3}.get(h.group(1))
    if ncomp is None:
        raise FieldError("%s: list type %s not supported" % (path, h.group(1)))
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
    raise FieldError("unbalanced parentheses")


def read_internal_field(path, ncells=None):
    """The internal field of a volScalarField / volVectorField as a list (a uniform field expanded
    to ncells entries when ncells is given)."""
    path = Path(path)
    if not path.is_file():
        raise FieldError("%s: file not found" % path)
    text = path.read_text()
    m = re.search(r"^internalField\b", text, re.M)
    if not m:
        raise FieldError("%s: no internalField" % path)
    kind, value = _value_after(text, m.end(), path, "internalField")
    if kind == "uniform":
        if ncells is None:
            raise FieldError("%s: uniform internalField, the cell count is needed" % path)
        return [value] * ncells
    return value


def read_patch_value(path, patch, nfaces=None):
    """The `value` entry of one patch of a volume field, as a list of face values."""
    path = Path(path)
    text = path.read_text()
    b = re.search(r"^boundaryField\b", text, re.M)
    p = re.compile(r"^\s*%s\s*\{" % re.escape(patch), re.M).search(text, b.end() if b else 0)
    if not p:
        raise FieldError("%s: no patch '%s' in boundaryField" % (path, patch))
    close = _matching(text.replace("{", "(").replace("}", ")"), p.end() - 1)
    v = re.compile(r"^\s*value\b", re.M).search(text, p.end(), close)
    if not v:
        raise FieldError("%s: patch '%s' has no value entry" % (path, patch))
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
        raise FieldError("%s: no internalField to replace" % path)
    path.write_text(pattern.sub(lambda _: new, text, count=1))
