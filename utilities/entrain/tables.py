"""Writers of the tools' tables: CSV files (written atomically, numbers to six digits unless a
column says otherwise) and the generated parts of markdown documents."""
import csv
import io
from pathlib import Path

from .files import write_atomic


def fmt(v, spec="%.6g"):
    """A table cell: empty for None, floats by `spec`, anything else as text."""
    if v is None:
        return ""
    if isinstance(v, float):
        return spec % v
    return str(v)


def plus_minus(mean, sd, spec="%.3g"):
    """"mean ± sd" for a markdown cell; "–" without a mean, the mean alone without a spread."""
    if mean is None:
        return "–"
    return (spec % mean) + ("" if sd is None else (" ± " + spec % sd))


def write_csv(path, columns, rows, formats=None):
    """rows: dicts (or sequences in the order of columns); formats: per-column printf specs."""
    formats = formats or {}
    out = io.StringIO()
    w = csv.writer(out, lineterminator="\n")
    w.writerow(columns)
    for row in rows:
        values = [row[c] for c in columns] if isinstance(row, dict) else list(row)
        w.writerow([fmt(v, formats.get(c, "%.6g")) for c, v in zip(columns, values)])
    write_atomic(Path(path), out.getvalue())


def markdown_table(header, rows):
    """The lines of a markdown table; cells are taken as they are."""
    lines = ["| " + " | ".join(header) + " |", "|" + "---|" * len(header)]
    lines += ["| " + " | ".join(str(c) for c in row) + " |" for row in rows]
    return lines


def splice(doc, begin, end, lines, title="# Results\n"):
    """Replaces the part of doc between the lines `begin` and `end` (markers included in lines),
    keeping the text around it; appends the part when the markers are missing."""
    doc = Path(doc)
    text = doc.read_text() if doc.is_file() else title
    if begin not in text or end not in text:
        text = text.rstrip() + "\n\n%s\n%s\n" % (begin, end)
    head, rest = text.split(begin, 1)
    tail = rest.split(end, 1)[1]
    doc.write_text(head + "\n".join(lines) + tail)
