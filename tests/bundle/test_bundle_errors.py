"""One test per bad input read_bundle must reject, each checking the error names the
file and the field."""
from __future__ import annotations

import io
import json
import wave

import numpy as np
import pytest

from physcan.bundle import read_bundle
from physcan.errors import BundleError

PROBES = "deformation/probes.csv"
FORCE = "deformation/probe_0000_force.npy"
PING = "sound/ping_0000.wav"


def edit_manifest(root, edit):
    m = json.loads((root / "bundle.json").read_text())
    edit(m)
    (root / "bundle.json").write_text(json.dumps(m))


def reject(root) -> BundleError:
    with pytest.raises(BundleError) as info:
        read_bundle(root)
    return info.value


def wav_bytes(pcm: np.ndarray, rate=8000, channels=1, width=2) -> bytes:
    buf = io.BytesIO()
    with wave.open(buf, "wb") as w:
        w.setnchannels(channels)
        w.setsampwidth(width)
        w.setframerate(rate)
        w.writeframes(pcm.tobytes())
    return buf.getvalue()


def test_missing_file_names_the_file_and_who_references_it(bundle_dir):
    (bundle_dir / FORCE).unlink()
    err = reject(bundle_dir)
    assert err.file == FORCE
    assert PROBES in err.field and "force_file" in err.field


def test_missing_manifest(bundle_dir):
    (bundle_dir / "bundle.json").unlink()
    assert reject(bundle_dir).file == "bundle.json"


@pytest.mark.parametrize("key, unit, hint", [("length", "mm", "metres"), ("force", "lbf", "4.448")])
def test_non_si_unit_is_rejected_with_a_hint(bundle_dir, key, unit, hint):
    edit_manifest(bundle_dir, lambda m: m["units"].__setitem__(key, unit))
    err = reject(bundle_dir)
    assert (err.file, err.field, err.value) == ("bundle.json", f"$.units.{key}", unit)
    assert hint in str(err)


def test_nan_in_force_record_names_row_and_column(bundle_dir):
    a = np.load(bundle_dir / FORCE)
    a[3, 2] = np.nan
    np.save(bundle_dir / FORCE, a)
    err = reject(bundle_dir)
    assert (err.file, err.field) == (FORCE, "row 3, column 2 (Fy)")


def test_inf_in_force_record_names_row_and_column(bundle_dir):
    a = np.load(bundle_dir / FORCE)
    a[7, 6] = -np.inf
    np.save(bundle_dir / FORCE, a)
    assert reject(bundle_dir).field == "row 7, column 6 (Tz)"


def test_vertex_out_of_range(bundle_dir):
    path = bundle_dir / PROBES
    lines = path.read_text().splitlines()
    fields = lines[2].split(",")
    fields[1] = "18"  # the finest level has 18 vertices
    lines[2] = ",".join(fields)
    path.write_text("\n".join(lines) + "\n")
    err = reject(bundle_dir)
    assert (err.file, err.field, err.value) == (PROBES, "line 3, column vertex", 18)
    assert "18" in err.allowed


def test_wav_at_another_sample_rate(bundle_dir):
    (bundle_dir / PING).write_bytes(wav_bytes(np.zeros(100, "<i2"), rate=16000))
    err = reject(bundle_dir)
    assert (err.file, err.field, err.value) == (PING, "sample_rate", 16000)


def test_wav_not_16_bit(bundle_dir):
    (bundle_dir / PING).write_bytes(wav_bytes(np.full(100, 128, np.uint8), width=1))
    err = reject(bundle_dir)
    assert (err.file, err.field, err.value) == (PING, "bits_per_sample", 8)


def test_wav_not_mono(bundle_dir):
    (bundle_dir / PING).write_bytes(wav_bytes(np.zeros(200, "<i2"), channels=2))
    err = reject(bundle_dir)
    assert (err.file, err.field, err.value) == (PING, "channels", 2)


def test_clipped_wav_names_the_first_clipped_sample(bundle_dir):
    pcm = np.zeros(100, "<i2")
    pcm[40:43] = 32767  # three consecutive samples at full scale: clipped
    (bundle_dir / PING).write_bytes(wav_bytes(pcm))
    err = reject(bundle_dir)
    assert (err.file, err.field) == (PING, "sample 40")


def test_two_full_scale_samples_are_not_clipping(bundle_dir):
    pcm = np.zeros(100, "<i2")
    pcm[40:42] = -32768
    pcm[60:62] = 32767
    (bundle_dir / PING).write_bytes(wav_bytes(pcm))
    assert read_bundle(bundle_dir).sound.pings[0].audio[40] == -1.0


def test_unknown_schema_version(bundle_dir):
    edit_manifest(bundle_dir, lambda m: m.__setitem__("schema_version", "2.0"))
    err = reject(bundle_dir)
    assert (err.file, err.field, err.value) == ("bundle.json", "$.schema_version", "2.0")


def test_schema_violation_names_the_json_path(bundle_dir):
    edit_manifest(bundle_dir, lambda m: m["instruments"]["force_sensor"]["gain"].pop())
    err = reject(bundle_dir)
    assert (err.file, err.field) == ("bundle.json", "$.instruments.force_sensor.gain")


def test_schema_violation_in_an_enum(bundle_dir):
    edit_manifest(bundle_dir, lambda m: m["created_by"].__setitem__("facility", "lab"))
    err = reject(bundle_dir)
    assert (err.file, err.field, err.value) == ("bundle.json", "$.created_by.facility", "lab")


def test_invalid_stroke_value(bundle_dir):
    name = "contact_texture/rub_0001_samples.npy"
    a = np.load(bundle_dir / name)
    a[5, 10] = 0.0
    np.save(bundle_dir / name, a)
    err = reject(bundle_dir)
    assert (err.file, err.field) == (name, "row 5, column 10 (stroke)")


def test_time_going_backwards(bundle_dir):
    name = "deformation/probe_0001_position.npy"
    a = np.load(bundle_dir / name)
    a[2, 0] = a[1, 0]
    np.save(bundle_dir / name, a)
    assert (reject(bundle_dir).file, reject(bundle_dir).field) == (name, "row 2, column 0 (t)")


def test_nonexistent_path(tmp_path):
    assert reject(tmp_path / "nope").field == "(path)"


def test_coarse_level_not_a_prefix_of_the_finest(bundle_dir, bundle):
    from physcan.bundle.ply import encode_ply
    v = bundle.geometry.level_vertices[:6].copy()
    v[4, 2] += 1e-3
    (bundle_dir / "geometry/level_0.ply").write_bytes(encode_ply(v, bundle.geometry.level_faces[0]))
    err = reject(bundle_dir)
    assert (err.file, err.field) == ("geometry/level_0.ply", "vertex 4")


def test_face_index_out_of_range(bundle_dir, bundle):
    from physcan.bundle.ply import encode_ply
    f = bundle.geometry.level_faces[0].copy()
    f[3, 1] = 6
    (bundle_dir / "geometry/level_0.ply").write_bytes(encode_ply(bundle.geometry.level_vertices[:6], f))
    err = reject(bundle_dir)
    assert (err.file, err.field, err.value) == ("geometry/level_0.ply", "face 3", [3, 6, 4])


def test_microphone_rate_must_match_the_sound_rate(bundle_dir):
    edit_manifest(bundle_dir, lambda m: m["instruments"]["microphone"].__setitem__("sample_rate_hz", 44100))
    err = reject(bundle_dir)
    assert (err.file, err.field, err.value) == ("bundle.json", "$.instruments.microphone.sample_rate_hz", 44100)


def test_schema_version_as_a_number_says_a_string_is_wanted(bundle_dir):
    edit_manifest(bundle_dir, lambda m: m.__setitem__("schema_version", 1.0))
    err = reject(bundle_dir)
    assert (err.field, err.value) == ("$.schema_version", 1.0)
    assert "has value 1.0; allowed: \"1.0\" (a string)" in str(err) and "quotes" in str(err)


def test_messages_show_plain_numbers_not_numpy_reprs(bundle_dir):
    name = "deformation/probe_0001_position.npy"
    a = np.load(bundle_dir / name)
    a[2, 0] = a[1, 0]
    np.save(bundle_dir / name, a)
    err = reject(bundle_dir)
    assert "np." not in str(err) and f"previous row's {float(a[1, 0])!r} s" in str(err)
    assert "np." not in str(BundleError("f", "x", np.float64(0.99), "≤ 1")) and type(
        BundleError("f", "x", np.float64(0.99), "≤ 1").value) is float
