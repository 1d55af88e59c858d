"""LiftParameters from keyword arguments, dicts and lifts files; the same validation errors as C++."""

import pickle

import pytest

import liftdyn


def test_bundled_lifts_are_the_seven_of_table_1(lifts, data_dir):
    assert len(lifts) == 7 and "GouPitan2" in lifts
    assert liftdyn.read_lifts(f"{data_dir}/ship_lifts.csv") == lifts


def test_keyword_dict_and_pickle_round_trip(lifts):
    p = lifts["GouPitan2"]
    fields = p.to_dict()
    assert fields["K"] == 3.0e7 and fields["name"] == "GouPitan2"
    assert liftdyn.LiftParameters(**fields) == p
    assert liftdyn.LiftParameters.from_dict(fields) == p
    assert pickle.loads(pickle.dumps(p)) == p
    assert eval(repr(p), {"LiftParameters": liftdyn.LiftParameters}) == p
    q = p.replace(K=2 * p.K, H=None)
    assert q.K == 2 * p.K and q.H is None and p.H == 113.0
    assert p.undamped().gamma1 == 0.0 and p.gamma1 > 0.0


def test_missing_and_unknown_fields_are_type_errors(lifts):
    fields = lifts["ShuiKou"].to_dict()
    del fields["Cs"]
    with pytest.raises(TypeError, match="missing field 'Cs'"):
        liftdyn.LiftParameters(**fields)
    with pytest.raises(TypeError, match="unknown field 'Kx'"):
        liftdyn.LiftParameters(**lifts["ShuiKou"].to_dict(), Kx=1.0)
    with pytest.raises(TypeError, match="K must be a real number, got str"):
        liftdyn.LiftParameters(**{**lifts["ShuiKou"].to_dict(), "K": "stiff"})


@pytest.mark.parametrize("field,value,requirement", [("K", -3e7, "> 0"), ("t2", -1.0, ">= 0"),
                                                     ("L", float("nan"), "finite"), ("H", 0.0, "> 0")])
def test_out_of_range_values_raise_the_library_message(lifts, field, value, requirement):
    with pytest.raises(ValueError) as error:
        lifts["ShuiKou"].replace(**{field: value})
    assert str(error.value).startswith(f"lift ShuiKou: {field} must be {requirement}, got ")


def test_a_malformed_lifts_file_gives_the_cli_message(cli, tmp_path, lifts):
    rows = (tmp_path / "bad.csv")
    good = lifts["GouPitan2"].to_dict()
    header = ",".join(liftdyn.FIELDS)
    values = ",".join(str(good[f]) for f in liftdyn.FIELDS).replace(str(good["K"]), "-1", 1)
    rows.write_text(f"name,{header}\n# a comment\nX,{values}\n")
    with pytest.raises(liftdyn.LiftDataError) as error:
        liftdyn.read_lifts(str(rows))
    assert isinstance(error.value, ValueError)
    done = cli("batch", "--lifts", rows, check=False)
    assert done.returncode == 2 and done.stdout == ""
    assert done.stderr.strip() == f"liftdyn: error: {error.value}"
    assert ":3:" in str(error.value) and "'K'" in str(error.value)
    with pytest.raises(liftdyn.LiftDataError, match="cannot open"):
        liftdyn.read_lifts(str(tmp_path / "absent.csv"))


def test_records_keep_published_values_and_text_parsing():
    records = liftdyn.bundled_lift_records()
    assert records[0].published["a_cr"] == 18.73 and records[0].line > 1
    text = "name," + ",".join(liftdyn.FIELDS) + "\n" + "A," + ",".join(["1"] * len(liftdyn.FIELDS)) + "\n"
    assert liftdyn.parse_lifts(text)["A"].K == 1.0
