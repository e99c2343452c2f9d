import io

import numpy as np

from physcan.progress import line_progress, stage_progress


def test_progress_without_a_terminal_is_a_line_per_quarter():
    out = io.StringIO()
    with line_progress(out) as stage:
        report = stage("mesh: repair")
        for x in np.linspace(0, 1, 41):
            report(x, "working")
    lines = out.getvalue().splitlines()
    assert len(lines) == 5 and lines[-1].endswith("mesh: repair: 100 % — working")
    with stage_progress(True, io.StringIO()) as stage:      # not a terminal: lines
        stage("x")(1.0, "done")
