"""entrain.dictionary on a temporary case dictionary: reading and setting entries through
foamDictionary, the errors' wording, both layouts of the model coefficients, and the parser of
the study tools' control files."""
import shutil

import pytest

from entrain import dictionary
from entrain.dictionary import DictionaryError

HEADER = """FoamFile
{
    version     2.0;
    format      ascii;
    class       dictionary;
    object      demProperties;
}
"""

FLAT = HEADER + """
dimension       2;
particles { diameter 200e-6; density 2650; }
contact { model linearSpringDashpot; friction 0.5; normalStiffness 1e5; }
wind { uStar 0.3; }  // [m/s]
"""

NESTED = HEADER + """
dimension       2;
contact
{
    model       linearSpringDashpot;
    linearSpringDashpotCoeffs { normalStiffness 1e5; friction 0.5; }
}
crust { bondModel parallelBond; parallelBondCoeffs { youngsModulus 1e8; } thickness 5; }
"""


@pytest.fixture(autouse=True)
def need_foam_dictionary():
    if shutil.which("foamDictionary") is None:
        pytest.fail("foamDictionary is not on PATH: utilities/installDependencies installs "
                    "OpenFOAM, which these tests need")


@pytest.fixture
def flat(tmp_path):
    path = tmp_path / "demProperties"
    path.write_text(FLAT)
    return path


@pytest.fixture
def nested(tmp_path):
    path = tmp_path / "nested"
    path.write_text(NESTED)
    return path


def test_get_reads_a_scoped_entry(flat):
    assert dictionary.get(flat, "wind/uStar") == "0.3"
    assert dictionary.get_number(flat, "particles/diameter") == pytest.approx(200e-6)
    assert dictionary.get(flat, "contact/model") == "linearSpringDashpot"


def test_set_entry_changes_only_that_entry(flat):
    dictionary.set_entry(flat, "wind/uStar", 0.1234)
    assert dictionary.get_number(flat, "wind/uStar") == pytest.approx(0.1234)
    assert dictionary.get_number(flat, "particles/density") == 2650
    dictionary.set_entry(flat, "particles/diameter", "3e-4")
    assert dictionary.get_number(flat, "particles/diameter") == pytest.approx(3e-4)


def test_set_entry_adds_a_missing_key(flat):
    dictionary.set_entry(flat, "wind/kappa", "0.4")
    assert dictionary.get_number(flat, "wind/kappa") == 0.4


def test_set_entry_in_a_missing_sub_dictionary_names_it(flat):
    with pytest.raises(DictionaryError) as e:
        dictionary.set_entry(flat, "crust/freeGrainsOnly", "true")
    assert str(flat) in str(e.value) and "crust/freeGrainsOnly" in str(e.value)


def test_missing_key_names_file_and_key(flat):
    with pytest.raises(DictionaryError) as e:
        dictionary.get(flat, "wind/uStr")
    assert str(flat) in str(e.value) and "wind/uStr" in str(e.value)


def test_missing_file_is_named(tmp_path):
    with pytest.raises(DictionaryError, match="file not found"):
        dictionary.get(tmp_path / "nothere", "a")


def test_non_number_names_key(flat):
    with pytest.raises(DictionaryError) as e:
        dictionary.get_number(flat, "contact/model")
    assert "contact/model" in str(e.value) and "not a number" in str(e.value)


def test_read_gives_the_nested_entries_without_the_header(flat):
    entries = dictionary.read(flat)
    assert "FoamFile" not in entries
    assert entries["particles"] == {"diameter": "0.0002", "density": "2650"}
    assert dictionary.lookup(entries, "wind/uStar") == "0.3"
    assert dictionary.lookup(entries, "wind/nothing") is None


def test_read_of_a_broken_file_names_it(tmp_path):
    path = tmp_path / "broken"
    path.write_text(HEADER + "wind { uStar 0.3;\n")
    with pytest.raises(DictionaryError) as e:
        dictionary.read(path)
    assert str(path) in str(e.value)


def test_locate_finds_a_key_in_either_layout(flat, nested):
    old, new = dictionary.read(flat), dictionary.read(nested)
    assert dictionary.locate(old, "contact/friction") == "contact/friction"
    assert dictionary.locate(new, "contact/friction") == \
        "contact/linearSpringDashpotCoeffs/friction"
    assert dictionary.locate(old, "contact/linearSpringDashpotCoeffs/friction") == \
        "contact/friction"
    assert dictionary.locate(new, "crust/youngsModulus") == "crust/parallelBondCoeffs/youngsModulus"
    assert dictionary.locate(new, "crust/thickness") == "crust/thickness"
    assert dictionary.locate(new, "contact/nothing") is None


def test_set_entries_writes_where_the_dictionary_has_the_key(flat, nested):
    dictionary.set_entries(nested, {"contact/friction": "0.3", "dimension": "3"})
    assert dictionary.get_number(nested, "contact/linearSpringDashpotCoeffs/friction") == 0.3
    assert dictionary.get_number(nested, "dimension") == 3
    assert dictionary.locate(dictionary.read(nested), "contact/friction") != "contact/friction"
    dictionary.set_entries(flat, {"contact/linearSpringDashpotCoeffs/friction": "0.7"})
    assert dictionary.get_number(flat, "contact/friction") == 0.7


def test_parse_reads_slash_keys_lists_and_blocks():
    d = dictionary.parse("seeds (1 2); variants { fast { set { numerics/sleeping on; } } }"
                         "points ((0 0) (100 5)); // a comment\n", "tradeDict")
    assert d["seeds"] == ["1", "2"]
    assert d["variants"]["fast"]["set"] == {"numerics/sleeping": "on"}
    assert d["points"] == [["0", "0"], ["100", "5"]]


@pytest.mark.parametrize("text, message", [
    ("points (0 1;", "a missing ')'"),
    ("threshold { lower 0.05;", "unexpected end"),
    ("a 1; }", "unexpected '}'"),
])
def test_parse_errors_name_the_file(text, message):
    with pytest.raises(DictionaryError) as e:
        dictionary.parse(text, "system/studyDict")
    assert message in str(e.value) and "system/studyDict" in str(e.value)


def test_number_refuses_text_and_infinity():
    assert dictionary.number("1e-3", "x") == 1e-3
    with pytest.raises(DictionaryError, match="'abc' is not a number"):
        dictionary.number("abc", "x")
    with pytest.raises(DictionaryError, match="not a finite number"):
        dictionary.number("inf", "x")
