//! Report figures as SVG documents, drawn with `plotters`' SVG backend.
//!
//! Line charts ([`Chart`]), stacked multi-panel figures ([`stacked_svg`]) and grouped bar charts
//! ([`grouped_bars_svg`], and [`grouped_bars_with_points_svg`] with the values behind each bar
//! as dots). Text (titles, axis labels, legends) is written as SVG `<text>` elements,
//! so no font files are needed. Series colours come from the Okabe-Ito palette, by series index.

use plotters::backend::SVGBackend;
use plotters::chart::MeshStyle;
use plotters::coord::ranged1d::{AsRangedCoord, KeyPointHint, NoDefaultFormatting, ValueFormatter};
use plotters::coord::types::RangedCoordf64;
use plotters::coord::Shift;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};
use std::fmt::Display;

/// The size of the charts a run directory holds (`fitness.svg`, `generalization.svg`), px.
pub const RUN_CHART_SIZE: (u32, u32) = (760, 440);

/// One line (or point set) of a chart.
#[derive(Clone, Debug)]
pub struct Series {
    /// Legend text.
    pub label: String,
    /// (x, y) points, in order of x for lines. Non-finite points are skipped.
    pub points: Vec<(f64, f64)>,
    /// How it is drawn.
    pub style: Style,
}

/// How a series is drawn.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Style {
    /// A solid line through the points.
    Line,
    /// A dashed line through the points.
    DashedLine,
    /// One dot per point, unconnected.
    Points,
}

/// A chart: title, axis labels, series. Colours are assigned in order from a fixed palette
/// (colour-blind safe: the Okabe-Ito palette), the same index = the same colour in every chart.
#[derive(Clone, Debug, Default)]
pub struct Chart {
    /// Drawn above the plot.
    pub title: String,
    /// Horizontal axis description.
    pub x_label: String,
    /// Vertical axis description.
    pub y_label: String,
    /// The data, drawn in order; series `i` gets palette colour `i` (cycling).
    pub series: Vec<Series>,
    /// Fixed y range; None = from the data (with a 5% margin; a flat series still gets a non-empty range).
    pub y_range: Option<(f64, f64)>,
    /// Fixed x range; None = from the data.
    pub x_range: Option<(f64, f64)>,
}

/// Why a chart could not be drawn.
#[derive(Debug, thiserror::Error)]
pub enum FigureError {
    /// No finite point in any series (or no panel, no bar value).
    #[error("chart `{0}` has no finite data point")]
    Empty(String),
    /// plotters' own error, as text (also: an invalid fixed range or mismatched bar data).
    #[error("chart `{title}`: {message}")]
    Draw {
        /// Title of the chart that failed.
        title: String,
        /// What went wrong.
        message: String,
    },
}

/// Okabe-Ito colours, reordered so that the first ones contrast well on white.
const PALETTE: [RGBColor; 8] = [
    RGBColor(0x00, 0x72, 0xB2), // blue
    RGBColor(0xD5, 0x5E, 0x00), // vermillion
    RGBColor(0x00, 0x9E, 0x73), // bluish green
    RGBColor(0xCC, 0x79, 0xA7), // reddish purple
    RGBColor(0xE6, 0x9F, 0x00), // orange
    RGBColor(0x56, 0xB4, 0xE9), // sky blue
    RGBColor(0x00, 0x00, 0x00), // black
    RGBColor(0xF0, 0xE4, 0x42), // yellow
];
const FONT: &str = "sans-serif";
const TITLE_SIZE: u32 = 22;
const LABEL_SIZE: u32 = 16;
const LEGEND_SIZE: u32 = 15;
const TICK_SIZE: u32 = 13;
const LIGHT_GRID: RGBColor = RGBColor(240, 240, 240);
/// Height of the band holding the document title of [`stacked_svg`].
const TITLE_BAND: u32 = 40;
const LEGEND_ROW: u32 = 20;
const LEGEND_MARKER: i32 = 24;

type Area<'a> = DrawingArea<SVGBackend<'a>, Shift>;
/// A chart context on the SVG backend; f64 axes unless said otherwise.
type Ctx<'a, 'b, X = RangedCoordf64, Y = RangedCoordf64> =
    ChartContext<'a, SVGBackend<'b>, Cartesian2d<X, Y>>;
type Range = (f64, f64);
type DrawError = DrawingAreaErrorKind<std::io::Error>;

fn colour(index: usize) -> RGBColor {
    PALETTE[index % PALETTE.len()]
}

/// Maps any displayable error to [`FigureError::Draw`] for the chart `title`.
fn draw_err<E: Display>(title: &str) -> impl Fn(E) -> FigureError + '_ {
    move |e| FigureError::Draw {
        title: title.to_string(),
        message: e.to_string(),
    }
}

/// Draws on a `width` x `height` SVG document and returns it, complete.
fn render(
    title: &str,
    width: u32,
    height: u32,
    draw: impl FnOnce(&Area) -> Result<(), FigureError>,
) -> Result<String, FigureError> {
    let mut buf = String::new();
    {
        let root = SVGBackend::with_string(&mut buf, (width, height)).into_drawing_area();
        root.fill(&WHITE).map_err(draw_err(title))?;
        draw(&root)?;
        root.present().map_err(draw_err(title))?;
    }
    Ok(buf)
}

impl Chart {
    /// The chart as an SVG document (width x height px).
    pub fn svg(&self, width: u32, height: u32) -> Result<String, FigureError> {
        self.ranges()?;
        render(&self.title, width, height, |root| self.draw_on(root))
    }

    /// Finite points of all series.
    fn finite_points(&self) -> impl Iterator<Item = (f64, f64)> + '_ {
        self.series
            .iter()
            .flat_map(|s| s.points.iter().copied())
            .filter(|(x, y)| x.is_finite() && y.is_finite())
    }

    /// The x and y ranges to draw: fixed ones checked, the others from the data.
    fn ranges(&self) -> Result<(Range, Range), FigureError> {
        let (xs, ys): (Vec<f64>, Vec<f64>) = self.finite_points().unzip();
        if xs.is_empty() {
            return Err(FigureError::Empty(self.title.clone()));
        }
        let x = match self.x_range {
            Some(r) => r,
            None => data_range(&xs, 0.0),
        };
        let y = match self.y_range {
            Some(r) => r,
            None => data_range(&ys, 0.05),
        };
        check_range(&self.title, "x", x)?;
        check_range(&self.title, "y", y)?;
        Ok((x, y))
    }

    /// Draws the chart (title, axes, series, legend) on `area`.
    fn draw_on(&self, area: &Area) -> Result<(), FigureError> {
        let (xr, yr) = self.ranges()?;
        let entries: Vec<Entry> = (self.series.iter().enumerate())
            .map(|(i, s)| (s.label.as_str(), i, Marker::Series(s.style)))
            .collect();
        let plot = legend_split(area, &entries, &self.title)?;
        let mut ctx = axes(&plot, &self.title, xr.0..xr.1, yr.0..yr.1)?;
        let x_tick = |v: &f64| tick_label(*v, xr);
        let y_tick = |v: &f64| tick_label(*v, yr);
        let mut mesh = ctx.configure_mesh();
        mesh.x_desc(self.x_label.as_str())
            .y_desc(self.y_label.as_str())
            .x_label_formatter(&x_tick)
            .y_label_formatter(&y_tick);
        draw_mesh(&mut mesh, &self.title)?;
        for (i, s) in self.series.iter().enumerate() {
            draw_series(&mut ctx, s, colour(i), xr, yr).map_err(draw_err(&self.title))?;
        }
        Ok(())
    }
}

/// `(min, max)` of `values` widened by `margin` x span on each side; never empty.
fn data_range(values: &[f64], margin: f64) -> Range {
    let lo = values.iter().copied().fold(f64::INFINITY, f64::min);
    let hi = values.iter().copied().fold(f64::NEG_INFINITY, f64::max);
    let span = hi - lo;
    if span > 0.0 {
        (lo - margin * span, hi + margin * span)
    } else {
        let pad = if lo != 0.0 { 0.05 * lo.abs() } else { 0.5 };
        (lo - pad, hi + pad)
    }
}

/// A tick label: shortest decimal form; values within rounding noise of 0 print as `0`.
fn tick_label(value: f64, (lo, hi): Range) -> String {
    let value = if value.abs() < (hi - lo) * 1e-9 {
        0.0
    } else {
        value
    };
    plotters::data::float::pretty_print_float(value, true)
}

fn check_range(title: &str, axis: &str, (lo, hi): Range) -> Result<(), FigureError> {
    if lo.is_finite() && hi.is_finite() && lo < hi {
        Ok(())
    } else {
        Err(FigureError::Draw {
            title: title.to_string(),
            message: format!("invalid {axis} range {lo}..{hi}"),
        })
    }
}

/// A chart context with optional caption and the usual label areas on `area`.
fn axes<'a, 'b, X: AsRangedCoord, Y: AsRangedCoord>(
    area: &'a Area<'b>,
    title: &str,
    x: X,
    y: Y,
) -> Result<Ctx<'a, 'b, X::CoordDescType, Y::CoordDescType>, FigureError> {
    let mut builder = ChartBuilder::on(area);
    if !title.is_empty() {
        builder.caption(title, (FONT, TITLE_SIZE));
    }
    builder
        .margin(10)
        .x_label_area_size(45)
        .y_label_area_size(65)
        .build_cartesian_2d(x, y)
        .map_err(draw_err(title))
}

/// Draws `mesh` (axes, ticks, grid; labelled by the caller) in the house style: tick and
/// axis-label fonts, one light grid line between labelled ones.
fn draw_mesh<X, Y, XT, YT>(
    mesh: &mut MeshStyle<'_, '_, X, Y, SVGBackend<'_>>,
    title: &str,
) -> Result<(), FigureError>
where
    X: Ranged<ValueType = XT> + ValueFormatter<XT>,
    Y: Ranged<ValueType = YT> + ValueFormatter<YT>,
{
    mesh.label_style((FONT, TICK_SIZE))
        .axis_desc_style((FONT, LABEL_SIZE))
        .max_light_lines(1)
        .light_line_style(LIGHT_GRID)
        .draw()
        .map_err(draw_err(title))
}

/// Draws one series, clipped to the ranges (plotters would pin outside points to the border).
/// A line run of one point (e.g. a single iteration) is drawn as a dot.
fn draw_series(
    ctx: &mut Ctx,
    series: &Series,
    colour: RGBColor,
    xr: Range,
    yr: Range,
) -> Result<(), DrawError> {
    let finite = series
        .points
        .iter()
        .copied()
        .filter(|(x, y)| x.is_finite() && y.is_finite());
    let style = colour.stroke_width(2);
    match series.style {
        Style::Points => {
            let inside = finite.filter(|&(x, y)| within(x, xr) && within(y, yr));
            let dots = inside.map(|p| Circle::new(p, 3, colour.filled()));
            ctx.draw_series(dots)?;
        }
        Style::Line | Style::DashedLine => {
            for run in clip_runs(finite, xr, yr) {
                if let [lone] = run[..] {
                    ctx.draw_series([Circle::new(lone, 3, colour.filled())])?;
                } else if series.style == Style::Line {
                    ctx.draw_series(LineSeries::new(run, style))?;
                } else {
                    ctx.draw_series(DashedLineSeries::new(run, 8, 5, style))?;
                }
            }
        }
    }
    Ok(())
}

fn within(v: f64, (lo, hi): Range) -> bool {
    lo <= v && v <= hi
}

/// Splits a polyline into the runs visible inside the box `xr` x `yr`, cutting segments at its edges.
fn clip_runs(
    points: impl Iterator<Item = (f64, f64)>,
    xr: Range,
    yr: Range,
) -> Vec<Vec<(f64, f64)>> {
    let points: Vec<(f64, f64)> = points.collect();
    let mut runs: Vec<Vec<(f64, f64)>> = Vec::new();
    let mut current: Vec<(f64, f64)> = Vec::new();
    if let [only] = points.as_slice() {
        if within(only.0, xr) && within(only.1, yr) {
            runs.push(vec![*only]);
        }
    }
    for pair in points.windows(2) {
        match clip_segment(pair[0], pair[1], xr, yr) {
            Some((a, b)) if a == b => {} // touches the box in one point only
            Some((a, b)) => {
                if current.last() != Some(&a) {
                    flush(&mut runs, &mut current);
                    current.push(a);
                }
                current.push(b);
            }
            None => flush(&mut runs, &mut current),
        }
    }
    flush(&mut runs, &mut current);
    runs
}

fn flush(runs: &mut Vec<Vec<(f64, f64)>>, current: &mut Vec<(f64, f64)>) {
    if !current.is_empty() {
        runs.push(std::mem::take(current));
    }
}

/// Liang-Barsky: the part of segment `a`-`b` inside the box, if any.
fn clip_segment(
    a: (f64, f64),
    b: (f64, f64),
    xr: Range,
    yr: Range,
) -> Option<((f64, f64), (f64, f64))> {
    let (dx, dy) = (b.0 - a.0, b.1 - a.1);
    let (mut t0, mut t1) = (0.0_f64, 1.0_f64);
    let edges = [
        (-dx, a.0 - xr.0),
        (dx, xr.1 - a.0),
        (-dy, a.1 - yr.0),
        (dy, yr.1 - a.1),
    ];
    for (p, q) in edges {
        if p == 0.0 {
            if q < 0.0 {
                return None;
            }
        } else if p < 0.0 {
            t0 = t0.max(q / p);
        } else {
            t1 = t1.min(q / p);
        }
    }
    if t0 > t1 {
        return None;
    }
    let at = |t: f64| {
        if t == 0.0 {
            a
        } else if t == 1.0 {
            b
        } else {
            (a.0 + t * dx, a.1 + t * dy)
        }
    };
    Some((at(t0), at(t1)))
}

/// What a legend entry shows beside its text.
#[derive(Clone, Copy)]
enum Marker {
    Series(Style),
    Bar,
}

/// Legend entry: label, palette index, marker.
type Entry<'s> = (&'s str, usize, Marker);

/// Legend rows: each row a list of (entry, x offset). Entries with empty labels are left out.
fn legend_rows<'s>(entries: &[Entry<'s>], width: i32) -> Vec<Vec<(Entry<'s>, i32)>> {
    let mut rows: Vec<Vec<(Entry, i32)>> = Vec::new();
    let mut x = 0;
    for &entry in entries.iter().filter(|e| !e.0.is_empty()) {
        let w = LEGEND_MARKER + 8 + text_width(entry.0, LEGEND_SIZE) + 20;
        if rows.is_empty() || (x + w > width && x > 0) {
            rows.push(Vec::new());
            x = 0;
        }
        rows.last_mut().expect("a row was pushed").push((entry, x));
        x += w;
    }
    rows
}

/// A rough width of `text` in `size` px (the SVG viewer lays the text out itself).
fn text_width(text: &str, size: u32) -> i32 {
    (text.chars().count() as f64 * f64::from(size) * 0.5).ceil() as i32
}

/// Draws the legend in a band at the bottom of `area`; returns the area left above it.
fn legend_split<'b>(
    area: &Area<'b>,
    entries: &[Entry],
    title: &str,
) -> Result<Area<'b>, FigureError> {
    let (w, h) = area.dim_in_pixel();
    let rows = legend_rows(entries, w as i32 - 20);
    if rows.is_empty() {
        return Ok(area.clone());
    }
    let band = (rows.len() as u32 * LEGEND_ROW + 6).min(h / 2);
    let (plot, legend) = area.split_vertically(h - band);
    for (r, row) in rows.iter().enumerate() {
        let y = r as i32 * LEGEND_ROW as i32 + LEGEND_ROW as i32 / 2;
        for &((label, index, marker), x) in row {
            draw_marker(&legend, (x + 10, y), colour(index), marker).map_err(draw_err(title))?;
            let style = TextStyle::from((FONT, LEGEND_SIZE).into_font())
                .pos(Pos::new(HPos::Left, VPos::Center));
            let at = (x + 10 + LEGEND_MARKER + 8, y);
            legend
                .draw(&Text::new(label, at, style))
                .map_err(draw_err(title))?;
        }
    }
    Ok(plot)
}

/// A legend marker whose left end is at `(x, y)`.
fn draw_marker(
    area: &Area,
    (x, y): (i32, i32),
    colour: RGBColor,
    marker: Marker,
) -> Result<(), DrawError> {
    let end = x + LEGEND_MARKER;
    match marker {
        Marker::Series(Style::Line) => area.draw(&PathElement::new(
            vec![(x, y), (end, y)],
            colour.stroke_width(2),
        )),
        Marker::Series(Style::DashedLine) => {
            let half = LEGEND_MARKER / 2;
            area.draw(&PathElement::new(
                vec![(x, y), (x + half - 3, y)],
                colour.stroke_width(2),
            ))?;
            area.draw(&PathElement::new(
                vec![(x + half + 3, y), (end, y)],
                colour.stroke_width(2),
            ))
        }
        Marker::Series(Style::Points) => {
            area.draw(&Circle::new((x + LEGEND_MARKER / 2, y), 3, colour.filled()))
        }
        Marker::Bar => area.draw(&Rectangle::new(
            [(x + 4, y - 6), (end - 4, y + 6)],
            colour.filled(),
        )),
    }
}

/// Several charts stacked vertically in one SVG (shared width, each `panel_height` px high), e.g.
/// a paper figure with panels (a)...(e). The document title is drawn on top, in a band of 40 px:
/// the document is `width` x (40 + `panels.len()` x `panel_height`) px. No panel gives
/// [`FigureError::Empty`] with the document title; a panel without data, with its own title.
pub fn stacked_svg(
    title: &str,
    panels: &[Chart],
    width: u32,
    panel_height: u32,
) -> Result<String, FigureError> {
    if panels.is_empty() {
        return Err(FigureError::Empty(title.to_string()));
    }
    for panel in panels {
        panel.ranges()?;
    }
    let height = TITLE_BAND + panels.len() as u32 * panel_height;
    render(title, width, height, |root| {
        let (band, rest) = root.split_vertically(TITLE_BAND);
        let style = TextStyle::from((FONT, TITLE_SIZE + 4).into_font().style(FontStyle::Bold))
            .pos(Pos::new(HPos::Center, VPos::Center));
        let centre = (width as i32 / 2, TITLE_BAND as i32 / 2);
        band.draw(&Text::new(title, centre, style))
            .map_err(draw_err(title))?;
        for (panel, area) in panels.iter().zip(rest.split_evenly((panels.len(), 1))) {
            panel.draw_on(&area)?;
        }
        Ok(())
    })
}

/// Grouped bars: one group per category, one bar per series in each group (e.g. success rate
/// of closed and open loop per experiment). `values[s][c]` is series s, category c.
///
/// Bars rise from 0; non-finite values get no bar. Without `y_range`, the range spans 0 and the
/// values with a 5% margin. The legend shows one colour swatch per series. Errors:
/// [`FigureError::Empty`] if no value is finite, [`FigureError::Draw`] if `values` is not
/// `series_labels.len()` rows of `categories.len()` values, or on a bad `y_range`.
#[allow(clippy::too_many_arguments)]
pub fn grouped_bars_svg(
    title: &str,
    y_label: &str,
    categories: &[String],
    series_labels: &[String],
    values: &[Vec<f64>],
    y_range: Option<(f64, f64)>,
    width: u32,
    height: u32,
) -> Result<String, FigureError> {
    grouped_bars_with_points_svg(
        title,
        y_label,
        categories,
        series_labels,
        values,
        &[],
        y_range,
        (width, height),
    )
}

/// [`grouped_bars_svg`] with the values the bars summarise drawn over them as dots: `points[s][c]`
/// are the values behind bar `values[s][c]` (e.g. each repetition behind their mean), so that
/// the spread shows. `points` is empty (no dots) or has the shape of `values`.
#[allow(clippy::too_many_arguments)]
pub fn grouped_bars_with_points_svg(
    title: &str,
    y_label: &str,
    categories: &[String],
    series_labels: &[String],
    values: &[Vec<f64>],
    points: &[Vec<Vec<f64>>],
    y_range: Option<(f64, f64)>,
    (width, height): (u32, u32),
) -> Result<String, FigureError> {
    let shape_ok = points.is_empty()
        || (points.len() == values.len()
            && points.iter().zip(values).all(|(p, v)| p.len() == v.len()));
    if !shape_ok {
        return Err(FigureError::Draw {
            title: title.to_string(),
            message: "points must have one list per bar".into(),
        });
    }
    let yr = bar_range(title, categories, series_labels, values, y_range)?;
    render(title, width, height, |root| {
        let entries: Vec<Entry> = (series_labels.iter().enumerate())
            .map(|(i, l)| (l.as_str(), i, Marker::Bar))
            .collect();
        let plot = legend_split(root, &entries, title)?;
        let mut ctx = axes(&plot, title, CategoryAxis(categories), yr.0..yr.1)?;
        let y_tick = |v: &f64| tick_label(*v, yr);
        let mut mesh = ctx.configure_mesh();
        mesh.disable_x_mesh()
            .y_desc(y_label)
            .y_label_formatter(&y_tick);
        draw_mesh(&mut mesh, title)?;
        ctx.draw_series(bar_rects(values, yr))
            .map_err(draw_err(title))?;
        ctx.draw_series(bar_points(values.len(), points, yr))
            .map_err(draw_err(title))?;
        Ok(())
    })
}

/// A small black dot per finite point, at the middle of its bar (see [`bar_rects`]).
fn bar_points(series: usize, points: &[Vec<Vec<f64>>], yr: Range) -> Vec<Circle<(f64, f64), i32>> {
    let width = 0.8 / series.max(1) as f64;
    let mut dots = Vec::new();
    for (s, row) in points.iter().enumerate() {
        for (c, values) in row.iter().enumerate() {
            let x = c as f64 + 0.1 + s as f64 * width + width * 0.46;
            for &v in values.iter().filter(|v| v.is_finite()) {
                dots.push(Circle::new((x, v.clamp(yr.0, yr.1)), 3, BLACK.filled()));
            }
        }
    }
    dots
}

/// Checks the shape of `values` and returns the y range to draw.
fn bar_range(
    title: &str,
    categories: &[String],
    series_labels: &[String],
    values: &[Vec<f64>],
    y_range: Option<Range>,
) -> Result<Range, FigureError> {
    let shape_ok =
        values.len() == series_labels.len() && values.iter().all(|v| v.len() == categories.len());
    if !shape_ok {
        return Err(FigureError::Draw {
            title: title.to_string(),
            message: format!(
                "values must be {} series x {} categories",
                series_labels.len(),
                categories.len()
            ),
        });
    }
    let finite: Vec<f64> = values
        .iter()
        .flatten()
        .copied()
        .filter(|v| v.is_finite())
        .collect();
    if finite.is_empty() {
        return Err(FigureError::Empty(title.to_string()));
    }
    let range = y_range.unwrap_or_else(|| {
        let (lo, hi) = data_range(&[finite.as_slice(), &[0.0]].concat(), 0.0);
        let span = hi - lo;
        let lo = if lo < 0.0 { lo - 0.05 * span } else { 0.0 };
        let hi = if hi > 0.0 { hi + 0.05 * span } else { 0.0 };
        (lo, hi)
    });
    check_range(title, "y", range)?;
    Ok(range)
}

/// One filled rectangle per finite value; group `c` spans x in [c, c+1], bars fill its middle 80%.
fn bar_rects(values: &[Vec<f64>], yr: Range) -> Vec<Rectangle<(f64, f64)>> {
    let width = 0.8 / values.len().max(1) as f64;
    let clamp = |v: f64| v.clamp(yr.0, yr.1);
    let mut rects = Vec::new();
    for (s, row) in values.iter().enumerate() {
        for (c, &v) in row.iter().enumerate().filter(|(_, v)| v.is_finite()) {
            let x0 = c as f64 + 0.1 + s as f64 * width;
            let corners = [(x0, clamp(0.0)), (x0 + width * 0.92, clamp(v))];
            rects.push(Rectangle::new(corners, colour(s).filled()));
        }
    }
    rects
}

/// The x axis of a bar chart: category `c` spans [c, c+1], its name is the tick at c + 0.5.
struct CategoryAxis<'s>(&'s [String]);

impl Ranged for CategoryAxis<'_> {
    type FormatOption = NoDefaultFormatting;
    type ValueType = f64;

    fn map(&self, value: &f64, (lo, hi): (i32, i32)) -> i32 {
        let n = self.0.len().max(1) as f64;
        (f64::from(lo) + value / n * f64::from(hi - lo)).round() as i32
    }

    fn key_points<Hint: KeyPointHint>(&self, _hint: Hint) -> Vec<f64> {
        (0..self.0.len()).map(|c| c as f64 + 0.5).collect()
    }

    fn range(&self) -> std::ops::Range<f64> {
        0.0..self.0.len().max(1) as f64
    }
}

impl ValueFormatter<f64> for CategoryAxis<'_> {
    fn format_ext(&self, value: &f64) -> String {
        let index = value.floor();
        let name = (index >= 0.0).then(|| self.0.get(index as usize));
        name.flatten().cloned().unwrap_or_default()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn line(label: &str, points: Vec<(f64, f64)>) -> Series {
        Series {
            label: label.into(),
            points,
            style: Style::Line,
        }
    }

    fn diagonal() -> Vec<(f64, f64)> {
        (0..=10).map(|i| (f64::from(i), f64::from(i))).collect()
    }

    fn two_lines() -> Chart {
        let falling = (0..=10)
            .map(|i| (f64::from(i), 10.0 - f64::from(i)))
            .collect();
        Chart {
            title: "Fitness per iteration".into(),
            x_label: "iteration".into(),
            y_label: "fitness".into(),
            series: vec![line("best", diagonal()), line("mean", falling)],
            ..Chart::default()
        }
    }

    /// The value of attribute `name` in the tag text `tag`.
    fn attr<'t>(tag: &'t str, name: &str) -> Option<&'t str> {
        let start = tag.find(&format!(" {name}=\""))? + name.len() + 3;
        Some(&tag[start..start + tag[start..].find('"')?])
    }

    /// The opening tags `<name ...>` of the document.
    fn tags<'t>(svg: &'t str, name: &str) -> Vec<&'t str> {
        let open = format!("<{name} ");
        svg.match_indices(&open)
            .map(|(i, _)| &svg[i..i + svg[i..].find('>').expect("tag ends")])
            .collect()
    }

    /// (stroke colour, points) of every polyline.
    fn polylines(svg: &str) -> Vec<(String, Vec<(f64, f64)>)> {
        let parse = |p: &str| {
            let (x, y) = p.split_once(',').expect("x,y");
            (x.parse().expect("x"), y.parse().expect("y"))
        };
        tags(svg, "polyline")
            .into_iter()
            .map(|t| {
                let points = attr(t, "points").expect("points");
                let stroke = attr(t, "stroke").expect("stroke").to_string();
                (stroke, points.split_whitespace().map(parse).collect())
            })
            .collect()
    }

    /// The text content of every `<text>` element.
    fn texts(svg: &str) -> Vec<String> {
        svg.split("<text ")
            .skip(1)
            .map(|t| {
                t[t.find('>').expect(">") + 1..t.find("</text>").expect("</text>")]
                    .trim()
                    .to_string()
            })
            .collect()
    }

    /// The box spanned by the mesh lines (`<line>` elements) = the plotting area.
    fn mesh_box(svg: &str) -> (f64, f64, f64, f64) {
        let mut b = (
            f64::INFINITY,
            f64::INFINITY,
            f64::NEG_INFINITY,
            f64::NEG_INFINITY,
        );
        for t in tags(svg, "line") {
            let n = |a: &str| {
                attr(t, a)
                    .expect("coordinate")
                    .parse::<f64>()
                    .expect("number")
            };
            let (xa, xb, ya, yb) = (n("x1"), n("x2"), n("y1"), n("y2"));
            b = (
                b.0.min(xa.min(xb)),
                b.1.min(ya.min(yb)),
                b.2.max(xa.max(xb)),
                b.3.max(ya.max(yb)),
            );
        }
        b
    }

    fn hex(c: RGBColor) -> String {
        format!("#{:02X}{:02X}{:02X}", c.0, c.1, c.2)
    }

    #[test]
    fn two_series_chart_is_an_svg_with_title_legend_axis_labels_and_one_polyline_per_line() {
        let svg = two_lines().svg(800, 400).expect("drawn");
        let trimmed = svg.trim();
        assert!(trimmed.starts_with("<svg"), "{}", &trimmed[..40]);
        assert!(trimmed.ends_with("</svg>"));
        let svg_tag = tags(&svg, "svg")[0];
        assert_eq!(
            (attr(svg_tag, "width"), attr(svg_tag, "height")),
            (Some("800"), Some("400"))
        );
        let texts = texts(&svg);
        for wanted in [
            "Fitness per iteration",
            "iteration",
            "fitness",
            "best",
            "mean",
        ] {
            assert!(
                texts.iter().any(|t| t == wanted),
                "no text {wanted:?} in {texts:?}"
            );
        }
        // Each line series is one polyline of 11 points in its palette colour; the legend
        // samples are 2-point polylines.
        let lines = polylines(&svg);
        for (i, _) in two_lines().series.iter().enumerate() {
            let own: Vec<_> = lines
                .iter()
                .filter(|(s, _)| *s == hex(PALETTE[i]))
                .collect();
            assert_eq!(
                own.iter().filter(|(_, p)| p.len() == 11).count(),
                1,
                "series {i}"
            );
            assert_eq!(
                own.iter().filter(|(_, p)| p.len() == 2).count(),
                1,
                "legend {i}"
            );
            assert_eq!(own.len(), 2);
        }
    }

    #[test]
    fn data_extremes_span_the_plotting_area_with_the_y_margin() {
        let svg = two_lines().svg(800, 400).expect("drawn");
        let (x0, y0, x1, y1) = mesh_box(&svg);
        assert!(
            x1 - x0 > 600.0 && y1 - y0 > 250.0,
            "plot box {x0},{y0} {x1},{y1}"
        );
        let (_, best) = polylines(&svg)
            .into_iter()
            .find(|(_, p)| p.len() == 11)
            .expect("series");
        for &(x, y) in &best {
            assert!(
                x0 <= x && x <= x1 && y0 <= y && y <= y1,
                "({x}, {y}) outside"
            );
        }
        let (first, last) = (best[0], best[10]);
        // x from the data without margin: the line spans the whole width.
        assert!((first.0 - x0).abs() <= 1.0 && (last.0 - x1).abs() <= 1.0);
        // y rises (SVG y points down) and spans 1 / 1.1 of the height (5% margin each side).
        assert!(first.1 > last.1);
        let share = (first.1 - last.1) / (y1 - y0);
        assert!((share - 1.0 / 1.1).abs() < 0.02, "y share {share}");
    }

    #[test]
    fn non_finite_points_are_skipped_and_all_nan_is_empty() {
        let mut chart = two_lines();
        chart.series = vec![line(
            "gappy",
            vec![
                (0.0, 0.0),
                (f64::NAN, 1.0),
                (2.0, f64::INFINITY),
                (3.0, 3.0),
                (4.0, 1.0),
            ],
        )];
        let svg = chart.svg(600, 300).expect("drawn");
        let lines = polylines(&svg);
        let own: Vec<_> = lines
            .iter()
            .filter(|(s, p)| *s == hex(PALETTE[0]) && p.len() != 2)
            .collect();
        assert_eq!(own.len(), 1);
        assert_eq!(own[0].1.len(), 3, "only the three finite points remain");
        // The ranges come from the finite points only: the line spans the plot box.
        let (x0, _, x1, _) = mesh_box(&svg);
        let (first, last) = (own[0].1[0], own[0].1[2]);
        assert!((first.0 - x0).abs() <= 1.0 && (last.0 - x1).abs() <= 1.0);

        chart.title = "nothing".into();
        chart.series = vec![line("nan", vec![(f64::NAN, 1.0), (2.0, f64::NAN)])];
        assert!(matches!(chart.svg(600, 300), Err(FigureError::Empty(t)) if t == "nothing"));
        chart.series.clear();
        assert!(matches!(chart.svg(600, 300), Err(FigureError::Empty(_))));
    }

    #[test]
    fn stacked_panels_have_their_titles_and_the_document_height() {
        let panels: Vec<Chart> = ["(a) pitch", "(b) roll", "(c) feedback"]
            .iter()
            .map(|t| Chart {
                title: t.to_string(),
                ..two_lines()
            })
            .collect();
        let svg = stacked_svg("Figure 6", &panels, 700, 250).expect("drawn");
        let svg_tag = tags(&svg, "svg")[0];
        assert_eq!(
            attr(svg_tag, "height"),
            Some("790"),
            "40 px title band + 3 x 250"
        );
        assert_eq!(attr(svg_tag, "width"), Some("700"));
        let texts = texts(&svg);
        assert_eq!(texts[..].iter().filter(|t| *t == "Figure 6").count(), 1);
        let y_of = |title: &str| {
            let t = tags(&svg, "text")
                .into_iter()
                .zip(&texts)
                .find(|(_, x)| *x == title);
            attr(t.expect(title).0, "y")
                .expect("y")
                .parse::<i32>()
                .expect("number")
        };
        let ys: Vec<i32> = ["Figure 6", "(a) pitch", "(b) roll", "(c) feedback"]
            .map(y_of)
            .to_vec();
        assert!(ys.windows(2).all(|w| w[0] < w[1]), "top to bottom: {ys:?}");
        assert!(
            ys[1] >= 40 && ys[2] >= 290 && ys[3] >= 540,
            "each in its panel: {ys:?}"
        );
        assert!(matches!(
            stacked_svg("none", &[], 700, 250),
            Err(FigureError::Empty(_))
        ));
        let mut bad = panels.clone();
        bad[1].series.clear();
        assert!(
            matches!(stacked_svg("t", &bad, 700, 250), Err(FigureError::Empty(t)) if t == "(b) roll")
        );
    }

    fn names(n: &[&str]) -> Vec<String> {
        n.iter().map(|s| s.to_string()).collect()
    }

    #[test]
    fn grouped_bars_draw_one_rectangle_per_category_and_series() {
        let categories = names(&["slope", "step", "push"]);
        let labels = names(&["closed loop", "open loop"]);
        let values = vec![vec![0.9, 0.8, 0.7], vec![0.4, 0.0, 0.6]];
        let svg = grouped_bars_svg(
            "Success",
            "rate",
            &categories,
            &labels,
            &values,
            Some((0.0, 1.0)),
            600,
            300,
        )
        .expect("drawn");
        let rects = tags(&svg, "rect");
        for s in 0..2 {
            let filled = rects
                .iter()
                .filter(|r| attr(r, "fill") == Some(&hex(PALETTE[s])))
                .count();
            assert_eq!(filled, 3 + 1, "3 bars + 1 legend swatch of series {s}");
        }
        assert_eq!(rects.len(), 3 * 2 + 2 + 1, "bars, swatches, background");
        let texts = texts(&svg);
        for wanted in [
            "Success",
            "rate",
            "slope",
            "step",
            "push",
            "closed loop",
            "open loop",
        ] {
            assert!(texts.iter().any(|t| t == wanted), "no text {wanted:?}");
        }
        // The tallest bar (0.9 of 1.0) is taller than the 0.4 one by 0.9 / 0.4.
        let height = |s: usize, nth: usize| {
            let r = rects
                .iter()
                .filter(|r| attr(r, "fill") == Some(&hex(PALETTE[s])))
                .nth(nth + 1);
            attr(r.expect("bar"), "height")
                .expect("height")
                .parse::<f64>()
                .expect("number")
        };
        assert!((height(0, 0) / height(1, 0) - 0.9 / 0.4).abs() < 0.05);
    }

    #[test]
    fn bars_with_points_draw_a_dot_per_repetition() {
        let categories = names(&["gyro", "reflex"]);
        let labels = names(&["paper set", "calibrated set"]);
        let values = vec![vec![0.5, 0.3], vec![0.4, 0.2]];
        let points = vec![
            vec![vec![0.4, 0.6], vec![0.3]],
            vec![vec![0.3, 0.5, f64::NAN], vec![]],
        ];
        let svg = grouped_bars_with_points_svg(
            "t",
            "y",
            &categories,
            &labels,
            &values,
            &points,
            Some((0.0, 1.0)),
            (600, 300),
        )
        .expect("drawn");
        assert_eq!(tags(&svg, "circle").len(), 5, "one dot per finite point");
        let bad = grouped_bars_with_points_svg(
            "t",
            "y",
            &categories,
            &labels,
            &values,
            &points[..1],
            None,
            (600, 300),
        );
        assert!(matches!(bad, Err(FigureError::Draw { .. })));
    }

    #[test]
    fn grouped_bars_skip_nan_and_check_the_shape() {
        let categories = names(&["a", "b"]);
        let labels = names(&["x"]);
        let svg = grouped_bars_svg(
            "t",
            "y",
            &categories,
            &labels,
            &[vec![1.0, f64::NAN]],
            None,
            400,
            300,
        )
        .expect("drawn");
        let bars = tags(&svg, "rect")
            .into_iter()
            .filter(|r| attr(r, "fill") == Some(&hex(PALETTE[0])))
            .count();
        assert_eq!(bars, 1 + 1, "one bar + one legend swatch");
        let short = grouped_bars_svg("t", "y", &categories, &labels, &[vec![1.0]], None, 400, 300);
        assert!(matches!(short, Err(FigureError::Draw { .. })));
        let nan = grouped_bars_svg(
            "t",
            "y",
            &categories,
            &labels,
            &[vec![f64::NAN; 2]],
            None,
            400,
            300,
        );
        assert!(matches!(nan, Err(FigureError::Empty(_))));
    }

    #[test]
    fn lines_leaving_a_fixed_range_are_cut_at_its_edge() {
        let runs = clip_runs(
            [(0.0, 0.0), (2.0, 2.0), (4.0, 0.0)].into_iter(),
            (0.0, 4.0),
            (0.0, 1.0),
        );
        assert_eq!(
            runs,
            vec![vec![(0.0, 0.0), (1.0, 1.0)], vec![(3.0, 1.0), (4.0, 0.0)]]
        );
        let mut chart = two_lines();
        chart.y_range = Some((2.0, 8.0));
        let svg = chart.svg(600, 300).expect("drawn");
        let (x0, y0, x1, y1) = mesh_box(&svg);
        let best = polylines(&svg)
            .into_iter()
            .find(|(s, p)| *s == hex(PALETTE[0]) && p.len() > 2);
        let best = best.expect("clipped series").1;
        assert_eq!(
            best.len(),
            7,
            "the points with 2 <= y <= 8, no duplicates at the edges"
        );
        assert!(best
            .iter()
            .all(|&(x, y)| x0 < x && x < x1 && y0 <= y && y <= y1));
    }

    #[test]
    fn ranges_are_never_empty_and_bad_fixed_ranges_are_errors() {
        assert_eq!(data_range(&[3.0, 3.0], 0.05), (2.85, 3.15));
        assert_eq!(data_range(&[0.0], 0.05), (-0.5, 0.5));
        assert_eq!(data_range(&[0.0, 10.0], 0.05), (-0.5, 10.5));
        let mut chart = two_lines();
        chart.y_range = Some((1.0, 1.0));
        assert!(matches!(chart.svg(400, 300), Err(FigureError::Draw { .. })));
        chart.y_range = None;
        chart.x_range = Some((0.0, f64::NAN));
        assert!(matches!(chart.svg(400, 300), Err(FigureError::Draw { .. })));
    }

    #[test]
    fn styles_and_colours_follow_the_series_index() {
        let mut chart = two_lines();
        chart.series[0].style = Style::Points;
        chart.series[1].style = Style::DashedLine;
        chart.title = "A & B <c>".into();
        let svg = chart.svg(600, 300).expect("drawn");
        assert!(svg.contains("A &amp; B &lt;c&gt;"), "title escaped");
        let circles = tags(&svg, "circle");
        let dots = circles
            .iter()
            .filter(|c| attr(c, "fill") == Some(&hex(PALETTE[0])))
            .count();
        assert_eq!(dots, 11 + 1, "one dot per point + legend dot");
        let dashes = polylines(&svg)
            .into_iter()
            .filter(|(s, _)| *s == hex(PALETTE[1]))
            .count();
        assert!(
            dashes > 5,
            "a dashed line is many short polylines: {dashes}"
        );
        assert_eq!(hex(colour(9)), hex(colour(1)), "the palette cycles");
    }

    #[test]
    fn tick_labels_are_short() {
        assert_eq!(tick_label(-1e-17, (-1.0, 1.0)), "0");
        assert_eq!(tick_label(0.30000000000000004, (0.0, 1.0)), "0.3");
    }
}
