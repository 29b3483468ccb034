"""trajectory.png: the drawing helper process (metrics/plot.py's Painter) and its fallback."""

import logging
import subprocess
import sys

import numpy as np

from sumo_acodwa.drivable import DrivableArea
from sumo_acodwa.geometry import Disc, Rect, ShapeSet
from sumo_acodwa.metrics.plot import Painter, draw_run, run_job


def _job(path):
    area = DrivableArea.box(0, -5, 60, 5)
    static = ShapeSet.from_shapes([Rect(20, 2, 0, 4.5, 1.8, kind="vehicle"), Disc(35, -2, 0.3, kind="poi")])
    xy = np.stack([np.linspace(2, 55, 80), np.sin(np.linspace(0, 3, 80))], -1)
    return run_job(path, area, static, xy, np.linspace(0, 8, 80), [xy[::10]], (2, 0), (55, 0), "test run")


def test_the_helper_draws_the_same_picture_as_this_process(tmp_path, caplog):
    here, there = tmp_path / "here.png", tmp_path / "there.png"
    draw_run(**_job(here))
    painter = Painter.start()
    assert painter.proc is not None
    helper = painter.proc
    with caplog.at_level(logging.WARNING):
        painter.draw([_job(there)])
    assert helper.returncode == 0 and painter.proc is None          # the helper drew it and is gone
    assert not [r for r in caplog.records if "helper" in r.getMessage()]
    assert there.read_bytes() == here.read_bytes() and len(here.read_bytes()) > 5000


def test_a_failed_helper_costs_no_picture(tmp_path, caplog):
    dead = subprocess.Popen([sys.executable, "-c", "import sys; sys.stdin.read(); sys.exit('no matplotlib here')"],
                            stdin=subprocess.PIPE, stdout=subprocess.PIPE, stderr=subprocess.PIPE)
    with caplog.at_level(logging.WARNING):
        Painter(dead).draw([_job(tmp_path / "a.png"), _job(tmp_path / "b.png")])
    assert (tmp_path / "a.png").stat().st_size > 5000 and (tmp_path / "b.png").stat().st_size > 5000
    msg = " ".join(r.getMessage() for r in caplog.records)
    assert "drew 0 of 2 pictures (no matplotlib here)" in msg


def test_an_unused_helper_is_stopped(tmp_path):
    painter = Painter.start()
    proc = painter.proc
    assert proc is not None
    painter.close()
    assert proc.poll() is not None and painter.proc is None
    painter.draw([_job(tmp_path / "c.png")])          # after close: drawn here
    assert (tmp_path / "c.png").stat().st_size > 5000


def _aligned_difference(a: np.ndarray, b: np.ndarray) -> float:
    """The fraction of pixels that differ clearly (by more than 40 of 255 in a channel) between two
    pictures, at the best of the offsets up to 2 pixels between them."""
    best = 1.0
    for dy in range(-2, 3):
        for dx in range(-2, 3):
            a_ = a[max(dy, 0):, max(dx, 0):]
            b_ = b[max(-dy, 0):, max(-dx, 0):]
            h, w = min(a_.shape[0], b_.shape[0]), min(a_.shape[1], b_.shape[1])
            best = min(best, float((np.abs(a_[:h, :w] - b_[:h, :w]).max(axis=2) > 40).mean()))
    return best


def test_one_drawing_gives_the_tight_picture_savefig_draws_twice_for(tmp_path, monkeypatch):
    import matplotlib.figure
    import matplotlib.image

    import sumo_acodwa.metrics.plot as plot
    one, two = tmp_path / "one.png", tmp_path / "two.png"
    saved: list = []
    savefig = matplotlib.figure.Figure.savefig
    monkeypatch.setattr(matplotlib.figure.Figure, "savefig", lambda fig, *a, **k: saved.append(a) or savefig(fig, *a, **k))
    draw_run(**_job(one))
    assert saved == []                                   # one drawing, no savefig
    monkeypatch.setattr(plot, "_save_tight", lambda fig, path, dpi, pad_inches: savefig(
        fig, path, dpi=dpi, bbox_inches="tight", pad_inches=pad_inches))
    draw_run(**_job(two))                                # savefig's own tight box
    a, b = (matplotlib.image.imread(p)[..., :3] * 255.0 for p in (one, two))
    assert abs(a.shape[0] - b.shape[0]) <= 2 and abs(a.shape[1] - b.shape[1]) <= 2, (a.shape, b.shape)
    assert (a.min(axis=2) < 250).mean() > 0.1            # a picture, not a blank
    assert _aligned_difference(a, b) < 0.03             # 0.016 (edges a fraction of a pixel apart); 6 px off: 0.06


def test_a_picture_beyond_the_margin_is_left_to_savefig(tmp_path, monkeypatch):
    import matplotlib.figure
    import matplotlib.image

    import sumo_acodwa.metrics.plot as plot
    monkeypatch.setattr(plot, "MARGIN_IN", 0.0)          # the legend under the x label leaves the canvas
    saved: list = []
    savefig = matplotlib.figure.Figure.savefig
    monkeypatch.setattr(matplotlib.figure.Figure, "savefig", lambda fig, *a, **k: saved.append(k) or savefig(fig, *a, **k))
    draw_run(**_job(tmp_path / "t.png"))
    assert [k.get("bbox_inches") for k in saved] == ["tight"]
    assert matplotlib.image.imread(tmp_path / "t.png").shape[0] > 100


def test_a_corridor_picture_gets_insets_of_its_tight_places_and_marks_where_the_ego_stood(tmp_path):
    """A 200 x 10 m strip (a metre 1.3 mm wide in the overview): the two places nearest an obstacle (a car 1.4 m beside the path at x = 40, a
    cone 2.5 m beside it at x = 150) become insets, nearest first; a 15-step stand and 5 reversing
    steps are found; the insets' row makes the picture taller than the same strip without them."""
    import matplotlib.image as mpimg
    area = DrivableArea.box(0, -5, 200, 5)
    static = ShapeSet.from_shapes([Rect(40, 1.4 + 0.9, 0, 4.5, 1.8, kind="vehicle"),
                                   Disc(150, -2.5 - 0.3, 0.3, kind="poi")])
    xs = np.concatenate([np.linspace(2, 100, 100), np.full(15, 100.0), np.linspace(100, 99, 5), np.linspace(99, 190, 90)])
    xy = np.stack([xs, np.zeros_like(xs)], -1)
    v = np.concatenate([np.full(100, 8.0), np.zeros(15), np.full(5, -1.0), np.full(90, 8.0)])
    class Lanes:        # eastbound below y = 0, westbound above it (a lane map's cells_at)
        def cells_at(self, pts):
            return np.where(pts[:, 1] > 0, np.pi, 0.0), np.ones(len(pts), bool)

    job = run_job(tmp_path / "t.png", area, static, xy, v, [xy[::20]], (2, 0), (190, 0), "strip", lanes=Lanes())
    arrows = job["arrows"]
    assert len(arrows) == 25 * 6 and np.all(np.sign(arrows[:, 2]) == np.where(arrows[:, 1] > 0, -1, 1))
    assert np.allclose(np.abs(arrows[:, 2]), 4.0) and np.allclose(arrows[:, 3], 0.0, atol=1e-9)   # 8 m apart
    (ax1, ay1, d1), (ax2, ay2, d2) = job["tight"]     # nothing else within 3 m of the path
    assert abs(ax1 - 40) <= 2.25 and abs(d1 - 1.4) < 1e-6 and abs(ax2 - 150) < 1.0 and abs(d2 - 2.5) < 0.01
    st = job["stops"]["stood"]
    assert st.shape == (1, 3) and st[0, 0] == 100.0 and st[0, 2] == 15
    assert len(job["stops"]["reverse"]) == 5
    draw_run(**job)
    draw_run(**dict(job, path=tmp_path / "plain.png", tight=[]))
    with_insets, plain = mpimg.imread(tmp_path / "t.png"), mpimg.imread(tmp_path / "plain.png")
    assert with_insets.shape[1] == plain.shape[1] and with_insets.shape[0] > plain.shape[0] + 150
