"""Recorder CSV import: every format variant, every bad file, the round trip, dialects, messages and a fuzzer."""

import codecs
import io
import re
import time

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from app.measured.state import read_upload
from model import ModelInputError, recorders, simulate
from model.cli import main
from model.importer import RecordingError, import_csv, read_recording, unit_in_header
from model.schema import COLUMN_NAMES
from tests.conftest import DATA

ROOT = DATA.parents[1]
TABLE = [(0.0, 0.0, 0.0, 0.0), (0.5, 1200.0, 600.0, 2.5), (1.0, 1400.0, 1300.0, 3.0)]


def table_text(
    separator=",",
    decimal=".",
    header=("Time [s]", "Pump speed [rpm]", "Turbine speed [rpm]", "M_T [daNm]"),
    units_row=None,
    preamble=(),
    time_scale=1.0,
):
    lines = list(preamble) + [separator.join(header)]
    if units_row:
        lines.append(separator.join(units_row))
    for t, n1, n2, m in TABLE:
        lines.append(separator.join(repr(v).replace(".", decimal) for v in (t * time_scale, n1, n2, m)))
    return "\n".join(lines) + "\n"


def check(recording):
    np.testing.assert_allclose(recording["time_s"], [0.0, 0.5, 1.0])
    np.testing.assert_allclose(recording["turbine_speed_rpm"], [0.0, 600.0, 1300.0])
    np.testing.assert_allclose(recording["turbine_torque_Nm"], [0.0, 25.0, 30.0])


@pytest.mark.parametrize("separator, decimal", [(",", "."), (";", ","), (";", "."), ("\t", "."), ("\t", ",")])
def test_separators_and_decimal_commas(separator, decimal):
    check(import_csv(table_text(separator, decimal)))


@pytest.mark.parametrize("encoding", ["utf-8", "utf-8-sig", "utf-16", "latin-1"])
def test_encodings(encoding):
    text = table_text(
        header=("Time [s]", "Pump speed [rpm]", "Turbine speed [rpm]", "M_T [daN·m]"),
        preamble=["Prüfstand: Kupplung 5 — 20 °C" if encoding != "latin-1" else "Prüfstand: 20 °C"],
    )
    if encoding == "latin-1":
        text = text.replace("daN·m", "daNm")
    check(import_csv(text.encode(encoding)))


def test_preamble_and_units_row():
    text = table_text(
        ";",
        ",",
        header=("Time", "Pump speed", "Turbine speed", "M_T"),
        units_row=("s", "1/min", "U/min", "daNm"),
        preamble=["Recorder;GDI", "Date;2014-01-28", "", "Channels;4"],
    )
    recording = check(import_csv(text)) or import_csv(text)
    assert recording.skipped_rows == 0


@pytest.mark.parametrize("unit, scale", [("ms", 1000.0), ("min", 1 / 60.0)])
def test_time_in_ms_and_minutes(unit, scale):
    check(
        import_csv(
            table_text(
                header=(f"Time [{unit}]", "Pump speed [rpm]", "Turbine speed [rpm]", "M_T [daNm]"), time_scale=scale
            )
        )
    )


def test_timestamps():
    text = (
        "Timestamp,Turbine speed [rpm]\n2014-01-28 10:00:00.000,0\n2014-01-28 10:00:00.500,600\n"
        "2014-01-28 10:00:01.000,1300\n"
    )
    recording = import_csv(text)
    np.testing.assert_allclose(recording["time_s"], [0.0, 0.5, 1.0])
    assert any("timestamps" in line for line in recording.report())


@pytest.mark.parametrize(
    "header, unit, factor",
    [
        ("Turbine speed [rad/s]", "speed", np.pi / 30),
        ("Turbine speed (Hz)", "speed", 1 / 60),
        ("Turbine speed [1/min]", "speed", 1.0),
        ("M_T (N.m)", "torque", 1.0),
        ("M_T [N*m]", "torque", 1.0),
        ("M_T [N·m]", "torque", 1.0),
        ("M_T [Nm]", "torque", 1.0),
        ("M_T [kNm]", "torque", 1e-3),
        ("M_T [kgf·m]", "torque", 1 / 9.80665),
        ("M_T [daNm]", "torque", 0.1),
    ],
)
def test_unit_spellings(header, unit, factor):
    value = 1300.0
    recording = import_csv(f"Time [s],{header}\n0,0\n1,{value * factor!r}\n")
    channel = "turbine_speed_rpm" if unit == "speed" else "turbine_torque_Nm"
    assert recording[channel][-1] == pytest.approx(value, rel=1e-9)


def test_temperature_in_kelvin():
    recording = import_csv("Time [s],Oil temperature [K]\n0,298.15\n1,373.15\n")
    np.testing.assert_allclose(recording["oil_temperature_C"], [25.0, 100.0])


def test_mapping_other_names():
    text = "Zeit [s];Drehzahl T [U/min];Moment T [daNm]\n0;0;0\n1;1300;3\n"
    recording = import_csv(
        text,
        mapping={
            "Zeit [s]": "time_s",
            "Drehzahl T [U/min]": "turbine_speed_rpm",
            "Moment T [daNm]": "turbine_torque_Nm",
        },
    )
    assert recording["turbine_torque_Nm"][-1] == pytest.approx(30.0)
    assert recording.source_columns["turbine_speed_rpm"] == "Drehzahl T [U/min]"


def test_unknown_columns_are_reported_not_used():
    recording = import_csv("Time [s],Vibration [g],Turbine speed [rpm]\n0,0.1,0\n1,0.2,5\n")
    assert recording.ignored_columns == ["Vibration [g]"] and recording.channels == ["turbine_speed_rpm"]


def test_skipped_rows_are_counted():
    recording = import_csv("Time [s],Turbine speed [rpm]\n0,0\n\n1,5\n2\n3,9\n")
    assert recording.skipped_rows == 2 and len(recording["time_s"]) == 3
    assert "3 rows read, 2 skipped" in recording.report()


def test_project_csv_round_trips_unchanged():
    result = simulate("runup", duration=2.0)
    buffer = io.StringIO()
    result.to_csv(buffer)
    recording = import_csv(buffer.getvalue())
    assert list(recording.columns) == list(COLUMN_NAMES)
    again = io.StringIO()
    recording.to_csv(again)
    assert again.getvalue() == buffer.getvalue()
    assert recording.conversions == ["1 empty cells read as missing values"]


def test_samples_import():
    braking = read_recording(ROOT / "assets" / "synthetic-braking.csv")
    assert braking.channels == [
        "motor_speed_rpm",
        "pump_speed_rpm",
        "turbine_speed_rpm",
        "pump_torque_Nm",
        "turbine_torque_Nm",
    ]
    assert 20.0 < braking["turbine_torque_Nm"][0] < 33.0, "daN m converted"
    mode2 = read_recording(ROOT / "assets" / "synthetic-mode2-ms.csv")
    assert mode2["time_s"][1] == pytest.approx(0.005) and mode2["time_s"][-1] == pytest.approx(6.0)


@pytest.mark.parametrize(
    "data, pattern",
    [
        (b"", "the file is empty"),
        (b"\n\n  \n", "the file is empty"),
        (b"Time [s],Turbine speed [rpm]\n", "header but no data rows"),
        (b"\x89PNG\r\n\x1a\n\x00\x00\x00\rIHDR", "binary or undecodable"),
        (bytes(range(1, 32)) * 20, "binary or undecodable"),
        (codecs.BOM_UTF8 + b"Time,x\n\xff\xfe\n", "cannot be decoded"),
        (b"Pump speed [rpm],Turbine speed [rpm]\n1,2\n3,4\n", r"no time column: none of 'Pump speed \[rpm\]'"),
        (b"Time [s],Turbine speed [rpm]\n0,1\n2,3\n1,4\n", r"row 4, column 'Time \[s\]': time 1 s does not increase"),
        (
            b"Time [s],Turbine speed [rpm]\n0,1\n1,fast\n",
            r"row 3, column 'Turbine speed \[rpm\]': 'fast' is not a number",
        ),
        (b"Time [s],Turbine speed [rpm],n_t [rpm]\n0,1,1\n1,2,2\n", "both turbine_speed_rpm: duplicated channel"),
        (b"Time [s],Turbine speed [furlongs]\n0,1\n1,2\n", r"unit 'furlongs' is not a speed unit"),
        (b"just some words\nwithout any table\n", "no table found"),
        (b"1,2\n3,4\n", "no table found"),
    ],
)
def test_bad_files(data, pattern):
    with pytest.raises(RecordingError, match=pattern):
        import_csv(data)


def test_size_limit():
    with pytest.raises(RecordingError, match=r"the file is 0.0 MiB, over the 0 MiB limit"):
        import_csv(b"Time [s],x\n" + b"0,1\n" * 100, max_bytes=100)


def test_bad_mapping():
    with pytest.raises(RecordingError, match="the mapping reads column 'a' as 'speed', which is not a channel"):
        import_csv("Time [s],a\n0,1\n", mapping={"a": "speed"})
    with pytest.raises(RecordingError, match="the mapping names column 'b', which the file does not have"):
        import_csv("Time [s],a\n0,1\n", mapping={"b": "turbine_speed_rpm"})


def test_missing_file(tmp_path):
    with pytest.raises(RecordingError, match="cannot read"):
        read_recording(tmp_path / "absent.csv")


CELLS = st.one_of(
    st.floats(allow_nan=False, allow_infinity=False, width=32).map(repr),
    st.text(max_size=6),
    st.sampled_from(["", "1,5", "-", "nan", "1e3", "Time", "rpm", "[s]", "\ufeff", "\x00"]),
)


@settings(max_examples=300, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(
    rows=st.lists(st.lists(CELLS, min_size=1, max_size=5), max_size=8),
    separator=st.sampled_from([",", ";", "\t"]),
    header=st.lists(
        st.sampled_from(
            ["Time [s]", "Time [ms]", "Turbine speed [rpm]", "M_T (daNm)", "x", "", "Timestamp", "Pump speed", "n_t"]
        ),
        max_size=5,
    ),
    encoding=st.sampled_from(["utf-8", "utf-16", "latin-1", "utf-8-sig"]),
)
def test_fuzzed_files_never_raise_anything_but_a_clear_error(rows, separator, header, encoding):
    text = "\n".join([separator.join(header)] + [separator.join(row) for row in rows])
    try:
        data = text.encode(encoding)
    except UnicodeEncodeError:
        data = text.encode("utf-8")
    try:
        recording = import_csv(data)
    except RecordingError as error:
        assert str(error)
    else:
        assert np.all(np.diff(recording["time_s"]) > 0)


ROWS_WITH_AN_ERROR = [
    (("0;1", "0,5;2", "1;fast", "2;3"), r"'fast' is not a number"),
    (("0;1", "0,5;2", "0;5", "2;3"), r"time 0 s does not increase"),
    (
        ("2014-01-28 10:00:00;1", "2014-01-28 10:00:01;2", "noon;3", "2014-01-28 10:00:03;4"),
        r"'noon' is neither a number nor a timestamp",
    ),
]


@pytest.mark.parametrize("units_row", [False, True])
@pytest.mark.parametrize("ending", ["\n", "\r\n"])
@pytest.mark.parametrize("rows, message", ROWS_WITH_AN_ERROR)
def test_an_error_names_the_row_as_the_file_numbers_its_lines(units_row, ending, rows, message):
    good, bad = rows[:2], rows[2]
    lines = [
        "Recorder;GDI 2000 …",
        "",
        "Time;Turbine speed",
        *(["s;rpm"] if units_row else []),
        *good,
        "",
        "x",
        bad,
        rows[3],
    ]
    data = ending.join(lines).encode("cp1252")  # "…" is byte 0x85, a line break to str.splitlines in Latin-1
    row = data.split(ending.encode()).index(bad.encode()) + 1  # as an editor numbers the file's lines
    with pytest.raises(RecordingError, match=message) as raised:
        import_csv(data)
    assert raised.value.row == row and str(raised.value).startswith(f"row {row}, column ")


NO_TIME = b"Zeit;Drehzahl T [U/min]\n0;1386\n1;1386\n"
TWO_TURBINE_SPEEDS = b"Time [s],Turbine speed [rpm],n_t [rpm]\n0,1,1\n1,2,2\n"


@pytest.mark.parametrize(
    "data, api, cli, dashboard",
    [
        (
            NO_TIME,
            "or pass mapping={'COLUMN': 'time_s'}",
            "or add --map COLUMN=time_s",
            "or write the line COLUMN=time_s under Column mapping and press Apply mapping",
        ),
        (
            TWO_TURBINE_SPEEDS,
            "another channel, pass mapping={'n_t [rpm]': 'CHANNEL'}",
            "another channel, add --map 'n_t [rpm]=CHANNEL'",
            "another channel, write the line n_t [rpm]=CHANNEL under Column mapping and press Apply mapping",
        ),
    ],
)
def test_a_remedy_is_worded_for_where_the_message_is_shown(tmp_path, capsys, data, api, cli, dashboard):
    with pytest.raises(RecordingError) as raised:
        import_csv(data)
    assert str(raised.value).endswith(api) and "--map" not in str(raised.value)
    (tmp_path / "bench.csv").write_bytes(data)
    assert main(["import-csv", str(tmp_path / "bench.csv"), "--out", str(tmp_path / "out.csv")]) == 2
    assert capsys.readouterr().err.strip().endswith(cli)
    with pytest.raises(ModelInputError) as raised:
        read_upload(data, {}, "bench.csv")
    assert str(raised.value).endswith(dashboard) and "--map" not in str(raised.value)


LOGGER = recorders.Dialect(
    "bench logger",
    signature=r"^Messschrieb",
    separators=("|",),
    decimals=",",
    aliases={"time_s": ("zeit",), "turbine_speed_rpm": ("drehzahl abtrieb",)},
)


def test_a_new_recorder_dialect_is_one_entry(monkeypatch):
    text = "Messschrieb|Prüfstand 3\nZeit|Drehzahl Abtrieb|Bemerkung\ns|U/min|\n0|0|\n0,5|600|Start\n1|1300|\n"
    with pytest.raises(RecordingError, match="no table found"):
        import_csv(text)
    monkeypatch.setattr(recorders, "DIALECTS", (LOGGER, *recorders.DIALECTS))
    recording = import_csv(text)
    np.testing.assert_allclose(recording["turbine_speed_rpm"], [0.0, 600.0, 1300.0])
    assert recording.ignored_columns == ["Bemerkung"]
    check(import_csv(table_text(";", ",")))  # a file without the signature is read as before


# --- issue 22: hostile headers and overflowing numbers ----------------------------------------------------------

OLD_UNIT_PATTERN = re.compile(r"^(?P<name>.*?)\s*[\[(](?P<unit>[^\])]*)[\])]\s*$")
"""The backtracking pattern the importer read units with, kept as the truth its one-pass reading must give."""


@settings(max_examples=400, deadline=None)
@given(st.text(alphabet="ab []()\t", max_size=14))
def test_the_one_pass_unit_reading_reads_as_the_old_pattern_did(cell):
    match = OLD_UNIT_PATTERN.match(cell)
    assert unit_in_header(cell) == ((match["name"], match["unit"]) if match else None)


def test_a_long_header_of_brackets_is_refused_at_once():
    """A 20 000-character cell of ``(`` held the old pattern 13 s (issue 22, F2): refused by its length now."""
    start = time.perf_counter()
    with pytest.raises(RecordingError, match="header cell of 20000 characters"):
        import_csv(("Time [s]," + "(" * 20000 + "\n0,1\n1,2\n").encode())
    assert time.perf_counter() - start < 0.5
    assert unit_in_header("(" * 10**6 + "]") == ("", "(" * (10**6 - 1))


def test_a_header_of_too_many_columns_is_refused():
    header = ",".join(["Time [s]", *(f"c{i}" for i in range(1000))])
    with pytest.raises(RecordingError, match="1001 columns, more than the 1000"):
        import_csv(f"{header}\n{','.join(['0'] * 1001)}\n".encode())


@pytest.mark.parametrize("cell", ["1e999", "-1e999"])
def test_a_number_that_overflows_is_named_by_row_and_column(cell):
    with pytest.raises(RecordingError) as refused:
        import_csv(f"Time [s],M_T [N m]\n0,1\n0.1,{cell}\n".encode())
    assert (refused.value.row, refused.value.column, refused.value.value) == (3, "M_T [N m]", cell)
    assert "overflows to infinity" in str(refused.value)


def test_a_number_that_overflows_in_its_unit_is_named_too():
    """9e307 is a finite number, but 9e307 daN m is 9e308 N m, past the largest float (1.8e308)."""
    with pytest.raises(RecordingError, match="overflows") as refused:
        import_csv(b"Time [s],M_T [daN m]\n0,1\n0.1,9e307\n")
    assert refused.value.row == 3


def test_the_command_line_refuses_an_overflowing_number(tmp_path, capsys):
    path = tmp_path / "inf.csv"
    path.write_text("Time [s],M_T [N m]\n0,1e999\n0.1,1\n")
    assert main(["import-csv", str(path), "--out", str(tmp_path / "o.csv")]) == 2
    assert "overflows to infinity" in capsys.readouterr().err
    assert not (tmp_path / "o.csv").exists()


def test_a_recording_of_many_ignored_columns_names_a_few_and_counts_them():
    header = ",".join(["Time [s]", *(f"extra {i}" for i in range(900))])
    recording = import_csv(f"{header}\n{','.join(['0'] * 901)}\n{','.join(['1'] * 901)}\n".encode())
    summary = [str(line) for line in recording.report()]
    ignored = [line for line in summary if "ignored" in line]
    assert ignored == ["900 columns ignored, the first: 'extra 0', 'extra 1', 'extra 2', 'extra 3', 'extra 4'"]
