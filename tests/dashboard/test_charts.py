"""The dashboard's server-side SVG charts: well-formed, accessible, escaped XML; ticks; point positions;
dropped points; empty data; heat-map colours, missing cells, 1-D sweeps; viridis against matplotlib."""

from __future__ import annotations

import itertools
import math
import re
import xml.etree.ElementTree as ET

import numpy as np
import pytest

from service.dashboard.charts import (
    OKABE_ITO,
    Series,
    _luminance,
    _text_color,
    heatmap_svg,
    line_chart_svg,
    linear_ticks,
    log_ticks,
    viridis,
)

NS = "{http://www.w3.org/2000/svg}"


def parse(svg: str) -> ET.Element:
    root = ET.fromstring(svg)  # raises if not well-formed
    assert root.tag == f"{NS}svg"
    return root


def group(root: ET.Element, cls: str) -> list[ET.Element]:
    return [g for g in root.iter(f"{NS}g") if g.get("class") == cls]


def texts(el: ET.Element) -> list[str]:
    return ["".join(t.itertext()) for t in el.iter(f"{NS}text")]


def circles(root: ET.Element) -> list[tuple[float, float]]:
    return [(float(c.get("cx")), float(c.get("cy"))) for c in root.iter(f"{NS}circle")]


def chart(*series: Series, **kw) -> ET.Element:
    kw = {"title": "Convergence", "x_label": "iteration", "y_label": "inconsistency", **kw}
    return parse(line_chart_svg(list(series), **kw))


def contrast(a: str, b: str) -> float:
    la, lb = sorted((_luminance(a), _luminance(b)), reverse=True)
    return (la + 0.05) / (lb + 0.05)


# ---------------------------------------------------------------------------------------------------------
# line chart


def test_line_chart_is_accessible_with_title_and_desc_summarising_the_series() -> None:
    root = chart(Series("top", [0, 1, 2], [1.0, 0.1, 0.01]), Series("sub", [0, 1], [0.5, 0.25]), log_y=True)
    assert root.get("role") == "img"
    assert root.get("viewBox") == "0 0 640 280"
    title_id, desc_id = root.get("aria-labelledby").split()
    title, desc = root.find(f"{NS}title"), root.find(f"{NS}desc")
    assert (title.get("id"), desc.get("id")) == (title_id, desc_id)
    assert title.text == "Convergence"
    assert "top: 3 points, last 0.01" in desc.text and "sub: 2 points, last 0.25" in desc.text
    assert "log scale" in desc.text


def test_ids_come_from_chart_id_or_the_title_and_are_valid_xml_ids() -> None:
    a = chart(Series("s", [0], [1]), chart_id="conv-1")
    b = chart(Series("s", [0], [1]), chart_id="conv-2")
    assert a.get("aria-labelledby") == "conv-1-title conv-1-desc"
    assert a.find(f"{NS}title").get("id") != b.find(f"{NS}title").get("id")
    c = chart(Series("s", [0], [1]), title="3 best <objective> & co")
    ident = c.find(f"{NS}title").get("id")
    assert re.fullmatch(r"[A-Za-z][A-Za-z0-9_-]*", ident)


@pytest.mark.parametrize("seed", range(20))
def test_log_ticks_are_consecutive_decades_covering_the_data(seed: int) -> None:
    rng = np.random.default_rng(seed)
    lo = 10.0 ** rng.uniform(-14, 3)
    hi = lo * 10.0 ** rng.uniform(0, 12)
    ticks = log_ticks(lo, hi)
    exps = [math.log10(t) for t in ticks]
    assert all(e == round(e) for e in exps)  # powers of ten
    assert len({b - a for a, b in itertools.pairwise(exps)}) == 1  # evenly spaced (every n decades)
    assert ticks[0] <= lo and ticks[-1] >= hi
    assert 3 <= len(ticks) <= 8 or len(ticks) == 2


def test_log_chart_labels_decades_like_1e_minus_3() -> None:
    root = chart(Series("top", [0, 1, 2, 3], [0.2, 3e-2, 4e-4, 3e-5]), log_y=True)
    labels = texts(group(root, "y-ticks")[0])
    assert labels == ["1e-5", "1e-4", "1e-3", "1e-2", "1e-1", "1e0"]


@pytest.mark.parametrize("seed", range(20))
def test_linear_ticks_use_1_2_5_steps_and_cover_the_data(seed: int) -> None:
    rng = np.random.default_rng(seed)
    lo = rng.uniform(-1e3, 1e3) * 10.0 ** rng.integers(-6, 4)
    hi = lo + abs(lo or 1) * rng.uniform(0.01, 5)
    ticks = linear_ticks(lo, hi)
    step = ticks[1] - ticks[0]
    mantissa = step / 10.0 ** math.floor(math.log10(step))
    assert min(abs(mantissa - m) for m in (1, 2, 5, 10)) < 1e-6
    assert np.allclose(np.diff(ticks), step)
    assert ticks[0] <= lo + 1e-9 * abs(step) and ticks[-1] >= hi - 1e-9 * abs(step)
    assert 2 <= len(ticks) <= 7


def test_integer_x_gets_integer_ticks() -> None:
    assert linear_ticks(0, 3, integer=True) == [0, 1, 2, 3]
    assert all(t == int(t) for t in linear_ticks(5, 5, integer=True))


@pytest.mark.parametrize("log_y", [False, True])
def test_larger_values_are_drawn_higher_and_later_x_further_right(log_y: bool) -> None:
    y = [3.0, 0.02, 700.0, 1.5, 45.0, 0.3]
    root = chart(Series("s", list(range(len(y))), y), log_y=log_y)
    pts = circles(root)
    assert len(pts) == len(y)
    by_value = [pts[i][1] for i in np.argsort(y)]
    assert all(a > b for a, b in itertools.pairwise(by_value))  # larger y -> smaller pixel y
    xs = [p[0] for p in pts]
    assert xs == sorted(xs) and len(set(xs)) == len(xs)


def test_points_lie_inside_the_plot_frame() -> None:
    root = chart(Series("s", [2, 3, 9], [-4.0, 10.0, 2.5]))
    frame = next(r for r in root.iter(f"{NS}rect") if r.get("class") == "frame")
    x0, y0 = float(frame.get("x")), float(frame.get("y"))
    x1, y1 = x0 + float(frame.get("width")), y0 + float(frame.get("height"))
    assert all(x0 <= cx <= x1 and y0 <= cy <= y1 for cx, cy in circles(root))


def test_non_finite_points_are_dropped_on_linear_axes() -> None:
    y = [1.0, math.nan, 2.0, math.inf, -math.inf, 0.0, -1.0]
    x = [0, 1, 2, 3, 4, 5, math.nan]
    root = chart(Series("s", x, y))
    assert len(circles(root)) == 3  # 1.0, 2.0, 0.0 (x nan drops the last)
    assert "s: 3 points, last 0" in root.find(f"{NS}desc").text


def test_non_positive_points_are_dropped_on_a_log_axis() -> None:
    y = [1.0, 0.0, -3.0, 1e-4, math.nan, 1e-2]
    root = chart(Series("s", range(len(y)), y), log_y=True)
    assert len(circles(root)) == 3
    assert "s: 3 points, last 0.01" in root.find(f"{NS}desc").text
    polyline = root.find(f".//{NS}polyline")
    assert len(polyline.get("points").split()) == 3


def test_one_point_and_all_equal_values_get_a_padded_range() -> None:
    for series in (Series("s", [4], [7.0]), Series("s", [1, 2, 3], [7.0, 7.0, 7.0])):
        for log_y in (False, True):
            root = chart(series, log_y=log_y)
            ys = [cy for _, cy in circles(root)]
            ticks = group(root, "y-ticks")[0]
            tick_ys = [float(t.get("y")) - 4 for t in ticks.iter(f"{NS}text")]
            assert len(tick_ys) >= 2 and min(tick_ys) < ys[0] < max(
                tick_ys
            )  # strictly inside, not on an edge


@pytest.mark.parametrize(
    "series",
    [
        [],
        [Series("s", [], [])],
        [Series("s", [0, 1], [math.nan, math.inf])],
        [Series("s", [0, 1], [0.0, -1.0])],
    ],
)
def test_no_data_gives_a_frame_saying_no_data_yet(series: list[Series]) -> None:
    root = parse(line_chart_svg(series, title="Convergence", x_label="it", y_label="inc", log_y=True))
    assert "no data yet" in texts(root)
    assert not circles(root) and root.find(f".//{NS}polyline") is None
    assert root.find(f"{NS}desc").text == "No data yet."


def test_labels_with_markup_are_escaped_and_still_parse() -> None:
    nasty = 'a < b & "c" > d \x01'
    svg = line_chart_svg(
        [Series("<script>alert(1)</script>", [0, 1], [1, 2]), Series("x & y", [0], [3])],
        title=nasty,
        x_label="<x>",
        y_label="y & z",
        chart_id='"><bad',
    )
    root = parse(svg)
    assert "<script" not in svg
    assert root.find(f"{NS}title").text == 'a < b & "c" > d '
    all_text = texts(root)
    assert {"<x>", "y & z", "<script>alert(1)</script>", "x & y"} <= set(all_text)
    assert re.fullmatch(r"[A-Za-z][A-Za-z0-9_-]*", root.find(f"{NS}title").get("id"))


def test_legend_names_each_series_only_when_there_are_several() -> None:
    two = chart(Series("top", [0, 1], [1, 2]), Series("sub-1", [0, 1], [2, 3]))
    assert texts(group(two, "legend")[0]) == ["top", "sub-1"]
    assert not group(chart(Series("top", [0, 1], [1, 2])), "legend")


def test_series_colours_default_to_okabe_ito_and_can_be_given() -> None:
    root = chart(Series("a", [0], [1]), Series("b", [0], [2]), Series("c", [0], [3], color="#123456"))
    strokes = [g.get("stroke") for g in group(root, "series")]
    assert strokes == [OKABE_ITO[0], OKABE_ITO[1], "#123456"]


def test_series_needs_as_many_x_as_y() -> None:
    with pytest.raises(ValueError, match="2 x values but 1 y values"):
        Series("s", [0, 1], [1.0])


# ---------------------------------------------------------------------------------------------------------
# heat map


def heat(z, x=(0.1, 0.2, 0.3), y=("a", "b"), **kw) -> ET.Element:
    kw = {"title": "Sweep", "x_label": "mass", "y_label": "ratio", "value_label": "fuel", **kw}
    return parse(heatmap_svg(list(x), list(y), z, **kw))


def cells(root: ET.Element) -> list[tuple[str, str, str, str]]:
    """(fill, text, text colour, tooltip) per cell, row by row."""
    out = []
    for g in group(root, "cell"):
        rect, text = g.find(f"{NS}rect"), g.find(f"{NS}text")
        out.append((rect.get("fill"), text.text, text.get("fill"), g.find(f"{NS}title").text))
    return out


def test_heatmap_has_one_rect_per_cell_with_min_at_viridis_0_and_max_at_viridis_1() -> None:
    root = heat([[1.0, 2.0, 3.0], [4.0, 5.0, 6.0]])
    got = cells(root)
    assert len(got) == 6 == len(list(group(root, "cells")[0].iter(f"{NS}rect")))
    assert got[0][0] == viridis(0.0) == "#440154" and got[5][0] == viridis(1.0) == "#fde725"
    assert got[2][0] == viridis(0.4)
    assert [c[1] for c in got] == ["1", "2", "3", "4", "5", "6"]
    assert got[4][3] == "mass=0.2, ratio=b: 5"


def test_heatmap_is_accessible_and_describes_the_grid() -> None:
    root = heat([[1.0, 2.0, None], [4.0, 5.0, 6.0]], chart_id="sweep-7")
    assert root.get("role") == "img" and root.get("aria-labelledby") == "sweep-7-title sweep-7-desc"
    desc = root.find(f"{NS}desc").text
    assert "mass (3 values)" in desc and "ratio (2 values)" in desc and "5 of 6 cells" in desc


def test_missing_or_non_finite_cells_are_grey_na_and_do_not_affect_the_scale() -> None:
    got = cells(heat([[None, 2.0, math.nan], [4.0, -1.0, 6.0]]))
    na = [c for c in got if c[1] == "n/a"]
    assert len(na) == 2 and all(c[0] == "#d9d9d9" for c in na)
    assert got[0][3] == "mass=0.1, ratio=a: n/a"
    assert got[4][0] == viridis(0) and got[5][0] == viridis(1)


def test_one_dimensional_sweep_is_one_row_without_a_y_axis() -> None:
    root = heat([[3.0, None, 1.0, 2.0]], x=[100, 200, 300, 400], y=[""], y_label="")
    got = cells(root)
    assert len(got) == 4
    assert got[0][3] == "mass=100: 3" and got[2][0] == viridis(0) and got[0][0] == viridis(1)
    assert not group(root, "y-ticks")
    assert texts(group(root, "x-ticks")[0]) == ["100", "200", "300", "400"]


def test_all_equal_values_get_the_middle_colour() -> None:
    got = cells(heat([[2.5, 2.5, 2.5], [2.5, None, 2.5]]))
    assert {c[0] for c in got if c[1] != "n/a"} == {viridis(0.5)}


def test_all_missing_draws_grey_cells_and_no_colour_bar() -> None:
    root = heat([[None, None, None], [None, None, None]])
    assert {c[1] for c in cells(root)} == {"n/a"}
    assert not group(root, "colorbar")


def test_empty_axes_give_no_data_yet() -> None:
    root = parse(heatmap_svg([], [""], [[]], title="t", x_label="x", y_label="", value_label="v"))
    assert "no data yet" in texts(root)


def test_text_colour_is_white_on_dark_and_black_on_light_cells() -> None:
    got = cells(heat([[0.0, 5.0, 10.0], [2.0, 8.0, 9.0]]))
    assert got[0][2] == "#ffffff"  # on #440154
    assert got[2][2] == "#000000"  # on #fde725
    for t in np.linspace(0, 1, 101):  # the choice is the higher-contrast one everywhere on the map
        fill = viridis(t)
        other = "#000000" if _text_color(fill) == "#ffffff" else "#ffffff"
        assert contrast(fill, _text_color(fill)) >= contrast(fill, other)
    assert _text_color("#d9d9d9") == "#000000"


def test_colour_bar_shows_min_max_and_value_label() -> None:
    root = heat([[0.5, 1.25, 2.0], [3.0, 4.0, 12.5]], value_format="{:.2f}")
    bar = group(root, "colorbar")[0]
    assert texts(bar) == ["0.50", "12.50", "fuel"]
    gradient = bar.find(f".//{NS}linearGradient")
    stops = [s.get("stop-color") for s in gradient.iter(f"{NS}stop")]
    assert stops[0] == viridis(0) and stops[-1] == viridis(1)
    assert bar.find(f"{NS}rect").get("fill") == f"url(#{gradient.get('id')})"


def test_heatmap_labels_are_escaped() -> None:
    root = heat(
        [[1.0, 2.0]], x=["<a>", "b & c"], y=["r<1"], x_label="m<&>", y_label="ratio & co", value_label="<v>"
    )
    assert cells(root)[1][3] == "m<&>=b & c, ratio & co=r<1: 2"
    assert {"<a>", "b & c", "r<1", "m<&>", "ratio & co", "<v>"} <= set(texts(root))


def test_heatmap_shape_mismatch_is_an_error() -> None:
    with pytest.raises(ValueError, match="2 rows of 3 values"):
        heatmap_svg([1, 2, 3], ["a", "b"], [[1, 2, 3]], title="t", x_label="x", y_label="y", value_label="v")


def test_many_long_column_labels_are_rotated_and_still_parse() -> None:
    labels = [f"design variable {i}" for i in range(20)]
    root = heat([list(range(20))], x=labels, y=[""])
    assert all("rotate(-45)" in t.get("transform", "") for t in group(root, "x-ticks")[0].iter(f"{NS}text"))


# ---------------------------------------------------------------------------------------------------------
# viridis


def rgb(hex_color: str) -> np.ndarray:
    return np.array([int(hex_color[i : i + 2], 16) for i in (1, 3, 5)])


def test_viridis_endpoints_clipping_and_format() -> None:
    assert viridis(0) == "#440154" and viridis(1) == "#fde725"
    assert viridis(-3) == viridis(0) and viridis(7) == viridis(1)
    assert all(re.fullmatch(r"#[0-9a-f]{6}", viridis(t)) for t in np.linspace(0, 1, 37))


def test_viridis_matches_matplotlib() -> None:
    cm = pytest.importorskip("matplotlib.cm")
    for t in np.linspace(0, 1, 11):  # the anchors: within rounding
        expected = np.round(np.array(cm.viridis(t)[:3]) * 255)
        assert np.abs(rgb(viridis(t)) - expected).max() <= 2, t
    for t in np.linspace(0.05, 0.95, 10):  # between anchors: linear interpolation of a curved map
        expected = np.round(np.array(cm.viridis(t)[:3]) * 255)
        assert np.abs(rgb(viridis(t)) - expected).max() <= 16, t
