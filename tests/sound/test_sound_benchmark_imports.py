"""benchmarks/sound_fit and benchmarks/sound_real both have a run.py: with both folders on
sys.path (as a script comparing them would put them) each still imports its own modules."""
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]


def test_both_sound_benchmarks_import_their_own_modules_side_by_side():
    code = (f"import sys; sys.path[:0] = [{str(ROOT / 'benchmarks' / 'sound_real')!r}, "
            f"{str(ROOT / 'benchmarks' / 'sound_fit')!r}, {str(ROOT)!r}]\n"
            "import run as bare\n"                # a script's own bare import caches sound_real's run.py
            "import benchmarks.sound_real.run as real, benchmarks.sound_fit.run as fit\n"
            "import benchmarks.sound_fit.crb_draws as draws\n"
            "assert real.CASES and real.HELD_OUT and fit.METHODS and draws.case_crb is fit.case_crb\n"
            "assert real.__file__ != fit.__file__ and 'sound_real' in bare.__file__\n"
            "print('ok')\n")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, cwd=str(ROOT), timeout=120)
    assert out.returncode == 0 and out.stdout.strip() == "ok", out.stderr[-2000:]
