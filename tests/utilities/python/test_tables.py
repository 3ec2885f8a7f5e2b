"""entrain.tables: the CSV writer's cells and header, markdown tables, and the splicing of a
document's generated part."""
import csv

from entrain import tables


def test_write_csv_formats_cells(tmp_path):
    path = tmp_path / "t.csv"
    tables.write_csv(path, ["uStar", "entrained", "responseTime", "mode"],
                     [dict(uStar=0.123456789, entrained=1, responseTime=None, mode="twoWay",
                           extra="not a column"),
                      dict(uStar=0.2, entrained=0, responseTime=3.5e-5, mode="oneWay")],
                     formats=dict(responseTime="%.2e"))
    text = path.read_text()
    assert text.splitlines()[0] == "uStar,entrained,responseTime,mode"
    rows = list(csv.DictReader(path.open()))
    assert rows[0] == dict(uStar="0.123457", entrained="1", responseTime="", mode="twoWay")
    assert rows[1]["responseTime"] == "3.50e-05"
    assert not (tmp_path / "t.csv.tmp").exists()  # replaced atomically


def test_write_csv_takes_sequences(tmp_path):
    path = tmp_path / "s.csv"
    tables.write_csv(path, ["a", "b"], [(1.5, "x"), (2, None)])
    assert path.read_text() == "a,b\n1.5,x\n2,\n"


def test_fmt_and_plus_minus():
    assert tables.fmt(None) == "" and tables.fmt(3) == "3" and tables.fmt(1 / 3) == "0.333333"
    assert tables.fmt(1 / 3, "%.2f") == "0.33"
    assert tables.plus_minus(0.1234, 0.005, "%.3f") == "0.123 ± 0.005"
    assert tables.plus_minus(0.1234, None, "%.3f") == "0.123"
    assert tables.plus_minus(None, 1) == "–"


def test_markdown_table():
    lines = tables.markdown_table(["bed", "u*t"], [["sand", "0.14"], ["crust", 0.5]])
    assert lines == ["| bed | u*t |", "|---|---|", "| sand | 0.14 |", "| crust | 0.5 |"]


def test_splice_replaces_only_the_generated_part(tmp_path):
    doc = tmp_path / "doc.md"
    doc.write_text("# T\n\nby hand\n<!-- B -->\nold\n<!-- E -->\nafter\n")
    tables.splice(doc, "<!-- B -->", "<!-- E -->", ["<!-- B -->", "new", "<!-- E -->"])
    assert doc.read_text() == "# T\n\nby hand\n<!-- B -->\nnew\n<!-- E -->\nafter\n"


def test_splice_appends_when_the_markers_are_missing(tmp_path):
    doc = tmp_path / "doc.md"
    doc.write_text("# T\n\ntext\n")
    tables.splice(doc, "<!-- B -->", "<!-- E -->", ["<!-- B -->", "part", "<!-- E -->"])
    assert doc.read_text() == "# T\n\ntext\n\n<!-- B -->\npart\n<!-- E -->\n"
