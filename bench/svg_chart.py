"""A small SVG line chart written by hand: log-scale x, linear y, one
polyline a series, an optional distinct marker a series, a legend on the
right. Standard library only, so the bench needs no plotting package.
"""
import math
from dataclasses import dataclass, field
from xml.sax.saxutils import escape

# Colour-blind-safe palette (Okabe-Ito), then greys once it runs out.
PALETTE = ["#0072B2", "#D55E00", "#009E73", "#CC79A7", "#E69F00", "#56B4E9", "#000000", "#F0E442"]
DASHES = ["", "7 4", "2 3", "9 3 2 3"]

WIDTH, HEIGHT = 900, 480
PLOT_LEFT, PLOT_TOP, PLOT_RIGHT, PLOT_BOTTOM = 70, 50, 640, 410
LEGEND_LEFT = 665


@dataclass
class Series:
    label: str
    points: list  # (x, y) in drawing order
    colour: str
    dash: str = ""
    marked: list = field(default_factory=list)  # (x, y) drawn with the distinct marker only
    point_labels: list = field(default_factory=list)  # a short text beside each of points


@dataclass
class Chart:
    title: str
    x_label: str
    y_label: str
    caption: str
    series: list
    marker_label: str = ""
    y_from: float = None  # the y axis reaches down to at least this value (1.0: the bound)
    legend_notes: list = field(default_factory=list)  # lines of text under the legend


def log_ticks(lo, hi):
    """1-2-5 ticks covering [lo, hi], and the axis ends snapped onto them."""
    ticks = []
    for decade in range(math.floor(math.log10(lo)) - 1, math.ceil(math.log10(hi)) + 1):
        ticks.extend(m * 10.0 ** decade for m in (1, 2, 5))
    below = [t for t in ticks if t <= lo * (1 + 1e-9)]
    above = [t for t in ticks if t >= hi * (1 - 1e-9)]
    start, end = below[-1], above[0]
    return start, end, [t for t in ticks if start * (1 - 1e-9) <= t <= end * (1 + 1e-9)]


def linear_ticks(lo, hi, most=8):
    """Round ticks from lo up past hi, the fewest steps of 1, 2 or 5 x 10^k that stay <= most."""
    span = max(hi - lo, 1e-9)
    for exponent in range(math.floor(math.log10(span)) - 2, math.floor(math.log10(span)) + 2):
        for m in (1, 2, 5):
            step = m * 10.0 ** exponent
            start = math.floor(lo / step + 1e-9) * step
            count = math.ceil((hi - start) / step - 1e-9)
            if count <= most:
                end = start + max(count, 1) * step
                return start, end, [start + i * step for i in range(max(count, 1) + 1)]
    return lo, hi, [lo, hi]


def tick_text(value):
    if value >= 1:
        return "%g" % round(value, 6)
    return ("%.3f" % value).rstrip("0")


class _Axes:
    def __init__(self, x_range, y_range):
        self.x0, self.x1 = math.log10(x_range[0]), math.log10(x_range[1])
        self.y0, self.y1 = y_range

    def px(self, x):
        share = (math.log10(x) - self.x0) / (self.x1 - self.x0)
        return PLOT_LEFT + share * (PLOT_RIGHT - PLOT_LEFT)

    def py(self, y):
        share = (y - self.y0) / (self.y1 - self.y0)
        return PLOT_BOTTOM - share * (PLOT_BOTTOM - PLOT_TOP)


def _text(x, y, body, anchor="start", size=12, extra=""):
    return '<text x="%.1f" y="%.1f" font-size="%d" text-anchor="%s"%s>%s</text>' % (
        x, y, size, anchor, extra, escape(body))


def _diamond(x, y, colour, r=6.5):
    return '<polygon points="%.1f,%.1f %.1f,%.1f %.1f,%.1f %.1f,%.1f" fill="white" stroke="%s" ' \
           'stroke-width="2"/>' % (x, y - r, x + r, y, x, y + r, x - r, y, colour)


def _axes_svg(chart, axes, x_ticks, y_ticks):
    out = ['<rect x="%d" y="%d" width="%d" height="%d" fill="none" stroke="#444"/>' % (
        PLOT_LEFT, PLOT_TOP, PLOT_RIGHT - PLOT_LEFT, PLOT_BOTTOM - PLOT_TOP)]
    for t in x_ticks:
        x = axes.px(t)
        out.append('<line x1="%.1f" y1="%d" x2="%.1f" y2="%d" stroke="#ddd"/>' % (x, PLOT_TOP, x, PLOT_BOTTOM))
        out.append(_text(x, PLOT_BOTTOM + 17, tick_text(t), "middle"))
    for t in y_ticks:
        y = axes.py(t)
        out.append('<line x1="%d" y1="%.1f" x2="%d" y2="%.1f" stroke="#ddd"/>' % (PLOT_LEFT, y, PLOT_RIGHT, y))
        out.append(_text(PLOT_LEFT - 6, y + 4, "%.2f" % t, "end"))
    out.append(_text((PLOT_LEFT + PLOT_RIGHT) / 2, PLOT_BOTTOM + 38, chart.x_label, "middle", 13))
    middle = (PLOT_TOP + PLOT_BOTTOM) / 2
    out.append(_text(18, middle, chart.y_label, "middle", 13, ' transform="rotate(-90 18 %.1f)"' % middle))
    return out


LABEL_CHAR_PX, LABEL_SIZE = 6.2, 10


def _overlaps(a, b):
    return a[0] < b[2] and b[0] < a[2] and a[1] < b[3] and b[1] < a[3]


def _label_spot(x, y, text, taken):
    """Where a point's label fits: (x, y, anchor) beside the point, clear of every box in taken, or None."""
    width = LABEL_CHAR_PX * len(text) + 1
    for lx, ly, anchor in ((x + 5, y - 6, "start"), (x + 5, y + 14, "start"),
                           (x - 5, y - 6, "end"), (x - 5, y + 14, "end")):
        left = lx if anchor == "start" else lx - width
        box = (left, ly - LABEL_SIZE + 1, left + width, ly + 2)
        inside = PLOT_LEFT <= box[0] and box[2] <= PLOT_RIGHT and PLOT_TOP <= box[1] and box[3] <= PLOT_BOTTOM
        if inside and not any(_overlaps(box, t) for t in taken):
            taken.append(box)
            return lx, ly, anchor
    return None


def _labels_svg(chart, axes):
    """Point labels, each kept off every point, marker and label drawn before it; one that fits nowhere is left out."""
    taken = []
    for s in chart.series:
        taken.extend((axes.px(x) - 4, axes.py(y) - 4, axes.px(x) + 4, axes.py(y) + 4) for x, y in s.points)
        taken.extend((axes.px(x) - 7, axes.py(y) - 7, axes.px(x) + 7, axes.py(y) + 7) for x, y in s.marked)
    out = []
    for s in chart.series:
        for (x, y), label in zip(s.points, s.point_labels):
            spot = _label_spot(axes.px(x), axes.py(y), label, taken)
            if spot:
                out.append(_text(spot[0], spot[1], label, spot[2], LABEL_SIZE, ' fill="%s"' % s.colour))
    return out


def _series_svg(series, axes):
    out = []
    if len(series.points) > 1:
        coords = " ".join("%.1f,%.1f" % (axes.px(x), axes.py(y)) for x, y in series.points)
        dash = ' stroke-dasharray="%s"' % series.dash if series.dash else ""
        out.append('<polyline points="%s" fill="none" stroke="%s" stroke-width="2"%s/>' % (
            coords, series.colour, dash))
    for x, y in series.points:
        out.append('<circle cx="%.1f" cy="%.1f" r="3" fill="%s"/>' % (axes.px(x), axes.py(y), series.colour))
    out.extend(_diamond(axes.px(x), axes.py(y), series.colour) for x, y in series.marked)
    return out


def _legend_svg(chart):
    out = []
    y = PLOT_TOP + 8
    for s in chart.series:
        dash = ' stroke-dasharray="%s"' % s.dash if s.dash else ""
        out.append('<line x1="%d" y1="%d" x2="%d" y2="%d" stroke="%s" stroke-width="2"%s/>' % (
            LEGEND_LEFT, y, LEGEND_LEFT + 28, y, s.colour, dash))
        out.append(_text(LEGEND_LEFT + 36, y + 4, s.label))
        y += 20
    if chart.marker_label:
        out.append(_diamond(LEGEND_LEFT + 14, y + 4, "#333"))
        out.append(_text(LEGEND_LEFT + 36, y + 8, chart.marker_label))
        y += 20
    for note in chart.legend_notes:
        out.append(_text(LEGEND_LEFT, y + 12, note, size=11, extra=' fill="#555"'))
        y += 15
    return out


def render(chart):
    """The chart as an SVG document (a string)."""
    xs = [x for s in chart.series for x, _ in s.points + s.marked]
    ys = [y for s in chart.series for _, y in s.points + s.marked]
    if chart.y_from is not None:
        ys.append(chart.y_from)
    x_lo, x_hi, x_ticks = log_ticks(min(xs), max(xs))
    y_lo, y_hi, y_ticks = linear_ticks(min(ys), max(ys))
    axes = _Axes((x_lo, x_hi), (y_lo, y_hi))
    body = ['<svg xmlns="http://www.w3.org/2000/svg" width="%d" height="%d" viewBox="0 0 %d %d" '
            'font-family="sans-serif">' % (WIDTH, HEIGHT, WIDTH, HEIGHT),
            '<rect width="100%" height="100%" fill="white"/>',
            _text(PLOT_LEFT, 28, chart.title, size=15, extra=' font-weight="bold"')]
    body.extend(_axes_svg(chart, axes, x_ticks, y_ticks))
    for s in chart.series:
        body.extend(_series_svg(s, axes))
    body.extend(_labels_svg(chart, axes))
    body.extend(_legend_svg(chart))
    body.append(_text(PLOT_LEFT, HEIGHT - 12, chart.caption, size=11, extra=' fill="#555"'))
    body.append("</svg>")
    return "\n".join(body) + "\n"
