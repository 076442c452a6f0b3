"""FMU state through fmpy: a rollback of the paper's closed loop (case 1 with a
bias, states taken at t1 = 50, run to t2 = 100) repeats bitwise; a second process with
fresh default instances continues bitwise from the serialized states; bad blobs are
refused with the check that failed and change nothing."""

import struct
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
from fmpy.fmi1 import FMICallException

from loop_state import open_loop, steps

ROOT = Path(__file__).resolve().parent.parent
H, T1, T2 = 0.01, 50.0, 100.0
N1, N2 = round(T1 / H), round((T2 - T1) / H)
BIAS = {"bias": 0.01}


@pytest.fixture
def loop(fmus):
    p, c = open_loop(fmus["plant"], fmus["ctrl"], BIAS)
    yield p, c
    for s in (p, c):
        s.close()


def test_rollback_of_the_closed_loop_is_bitwise(loop):
    p, c = loop
    steps(p, c, 0.0, N1, H)
    states = [s.fmu.getFMUstate() for s in (p, c)]
    first = steps(p, c, T1, N2, H)
    for s, st in zip((p, c), states):
        s.fmu.setFMUstate(st)
    again = steps(p, c, T1, N2, H)
    assert first.tobytes() == again.tobytes()
    assert abs(first[-1, 0] - 0.5) < 0.1  # on its way to r = 0.5 (slowest mode exp(-0.0186 t))
    for s, st in zip((p, c), states):
        s.fmu.freeFMUstate(st)


def test_a_second_process_continues_bitwise_from_the_serialized_states(loop, fmus, tmp_path):
    p, c = loop
    steps(p, c, 0.0, N1, H)
    blobs = []
    for s in (p, c):
        st = s.fmu.getFMUstate()
        blob = s.fmu.serializeFMUstate(st)
        s.fmu.freeFMUstate(st)
        path = tmp_path / f"{s.label}.state"
        path.write_bytes(blob)
        blobs.append(path)
        print(f"{s.label}: serialized state {len(blob)} bytes")
    here = steps(p, c, T1, N2, H)
    out = tmp_path / "there.npy"
    r = subprocess.run([sys.executable, str(ROOT / "tests" / "loop_state.py"), fmus["plant"], fmus["ctrl"],
                        *map(str, blobs), str(T1), str(N2), str(H), str(out)],
                       capture_output=True, text=True, timeout=300)
    assert r.returncode == 0, r.stdout + r.stderr
    assert "bias=0.01" in r.stdout  # the parameter came with the state, not from defaults
    there = np.load(out)
    assert here.tobytes() == there.tobytes()


def test_bad_blobs_are_refused_and_the_instance_is_unchanged(loop):
    p, c = loop
    steps(p, c, 0.0, 100, H)
    st, cst = p.fmu.getFMUstate(), c.fmu.getFMUstate()
    blob = p.fmu.serializeFMUstate(st)
    other = c.fmu.serializeFMUstate(cst)
    bad = {
        "empty": (b"", "empty"),
        "truncated": (blob[:-7], "truncated or padded"),
        "corrupted": (blob[:200] + bytes([blob[200] ^ 1]) + blob[201:], "checksum"),
        "newer version": (blob[:8] + struct.pack("<I", 99) + blob[12:], "format version 99 is newer"),
        "another model": (other, "not \"tora_plant\""),
    }
    # The documented byte form (README, docs/fmu-layer.md): magic, format version, size.
    assert blob[:8] == b"FMUSTATE" and struct.unpack("<I", blob[8:12]) == (3,)
    assert (len(blob), len(other)) == (1048, 1548)
    for what, (b, want) in bad.items():
        p.log.clear()
        with pytest.raises(FMICallException, match="fmi2DeSerializeFMUstate failed with status 3"):
            p.fmu.deSerializeFMUstate(b)
        assert any(s == "Error" and want in m for s, _, m in p.log), (what, p.log)
    # Unchanged: the run goes on exactly as from the state taken before the refusals.
    after = steps(p, c, 1.0, 10, H)
    p.fmu.setFMUstate(st)
    c.fmu.setFMUstate(cst)
    assert after.tobytes() == steps(p, c, 1.0, 10, H).tobytes()
    p.fmu.freeFMUstate(st)
    # The controller's state object handed to the plant: refused as another FMU's (an
    # fmi2Error; the plant is not used after it).
    p.log.clear()
    with pytest.raises(FMICallException, match="fmi2SetFMUstate failed with status 3"):
        p.fmu.setFMUstate(cst)
    assert any(s == "Error" and "taken from another FMU, not from tora_plant" in m for s, _, m in p.log), p.log
    c.fmu.freeFMUstate(cst)
