//! CourtVision play-by-play files (the Hawk-Eye data the Grand Slams publish), read by column
//! name: real files carry many more columns than these, in any order.
//!
//! Two spellings of the columns are read: the compact one of a table of serves (`match`,
//! `point`, `speed_kph`, `hit_x` … `ret_z`) and the one of a whole match file (`point_ID`,
//! `serve_speed_kph` as "187 KPH", `x_ball_serve_impact` … `serve_return_impact_z`). Positions
//! are in Hawk-Eye's frame and are turned into ours ([`super::HawkEyeFrame`]).

use glam::DVec3;

use super::{CourtKind, CourtSide, HawkEyeFrame, TrackedServe};

/// A column by its accepted names (the first is the compact spelling).
struct Column(&'static [&'static str]);

const MATCH: Column = Column(&["match", "match_id"]);
const POINT: Column = Column(&["point", "point_ID"]);
const SERVE_NUMBER: Column = Column(&["serve_num"]);
const SPEED_KMH: Column = Column(&["speed_kph", "serve_speed_kph"]);
const SERVER: Column = Column(&["server", "server_id"]);
const SIDE: Column = Column(&["court_side"]);

/// A point's three columns, by accepted names.
struct PointColumns([Column; 3]);

const IMPACT: PointColumns = PointColumns([
    Column(&["hit_x", "x_ball_serve_impact"]),
    Column(&["hit_y", "y_ball_serve_impact"]),
    Column(&["hit_z", "z_ball_serve_impact"]),
]);
const NET: PointColumns = PointColumns([
    Column(&["net_x", "x_net_serve"]),
    Column(&["net_y", "y_net_serve"]),
    Column(&["net_z", "z_net_serve"]),
]);
const BOUNCE: PointColumns = PointColumns([
    Column(&["bounce_x", "x_serve_bounce"]),
    Column(&["bounce_y", "y_serve_bounce"]),
    Column(&["bounce_z", "z_serve_bounce"]),
]);
const RETURN: PointColumns = PointColumns([
    Column(&["ret_x", "serve_return_impact_x"]),
    Column(&["ret_y", "serve_return_impact_y"]),
    Column(&["ret_z", "serve_return_impact_z"]),
]);

/// Why a file could not be read at all.
#[derive(Debug, thiserror::Error)]
pub enum ReadError {
    /// Not CSV, or not readable.
    #[error("{0}")]
    Csv(#[from] csv::Error),
    /// A column every serve needs is missing from the header.
    #[error("no column {0} (a CourtVision file names it so; accepted: {1})")]
    MissingColumn(&'static str, String),
}

/// A row that is not a serve SpinLab can use, and why.
#[derive(Clone, Debug, PartialEq)]
pub struct Skipped {
    /// The row's line in the file (the header is line 1).
    pub line: u64,
    /// The row's id as far as it could be read (`match/point`).
    pub id: String,
    /// Why it was left out.
    pub reason: String,
}

impl Skipped {
    /// Why, with where: "line 12: no bounce point".
    pub fn why(&self) -> String {
        format!("line {}: {}", self.line, self.reason)
    }
}

/// What a file held: its serves in file order, and the rows left out with their reasons.
#[derive(Clone, Debug, Default)]
pub struct Read {
    /// The serves.
    pub serves: Vec<TrackedServe>,
    /// The rows that were not serves SpinLab can use.
    pub skipped: Vec<Skipped>,
}

/// Where each wanted column is in this file's header.
struct Layout {
    match_id: Option<usize>,
    point: Option<usize>,
    serve_number: Option<usize>,
    server: Option<usize>,
    side: Option<usize>,
    speed_kmh: usize,
    impact: [usize; 3],
    net: Option<[usize; 3]>,
    bounce: Option<[usize; 3]>,
    return_contact: Option<[usize; 3]>,
}

fn find(header: &csv::StringRecord, column: &Column) -> Option<usize> {
    column
        .0
        .iter()
        .find_map(|name| header.iter().position(|h| h.trim() == *name))
}

fn find_point(header: &csv::StringRecord, columns: &PointColumns) -> Option<[usize; 3]> {
    let [x, y, z] = &columns.0;
    Some([find(header, x)?, find(header, y)?, find(header, z)?])
}

fn required(header: &csv::StringRecord, column: &Column) -> Result<usize, ReadError> {
    find(header, column).ok_or_else(|| ReadError::MissingColumn(column.0[0], column.0.join(" or ")))
}

impl Layout {
    fn of(header: &csv::StringRecord) -> Result<Self, ReadError> {
        let impact = [
            required(header, &IMPACT.0[0])?,
            required(header, &IMPACT.0[1])?,
            required(header, &IMPACT.0[2])?,
        ];
        Ok(Self {
            match_id: find(header, &MATCH),
            point: find(header, &POINT),
            serve_number: find(header, &SERVE_NUMBER),
            server: find(header, &SERVER),
            side: find(header, &SIDE),
            speed_kmh: required(header, &SPEED_KMH)?,
            impact,
            net: find_point(header, &NET),
            bounce: find_point(header, &BOUNCE),
            return_contact: find_point(header, &RETURN),
        })
    }
}

/// A number, or `None` for an empty field or NA; a leading number is read from "187 KPH".
fn number(text: &str) -> Result<Option<f64>, String> {
    let text = text.trim();
    if text.is_empty() || text.eq_ignore_ascii_case("na") || text.eq_ignore_ascii_case("nan") {
        return Ok(None);
    }
    let numeric = text.split_whitespace().next().unwrap_or(text);
    match numeric.parse::<f64>() {
        Ok(v) if v.is_finite() => Ok(Some(v)),
        _ => Err(format!("'{text}' is not a number")),
    }
}

fn point(record: &csv::StringRecord, at: [usize; 3]) -> Result<Option<DVec3>, String> {
    let mut xyz = [0.0; 3];
    for (value, index) in xyz.iter_mut().zip(at) {
        match number(record.get(index).unwrap_or(""))? {
            Some(v) => *value = v,
            None => return Ok(None),
        }
    }
    Ok(Some(DVec3::from(xyz)))
}

/// Reads a CourtVision file. `source` names the match where the file has no match column
/// (a whole match file: its file name, e.g. `atp_australian_open_2020MS101_pbp`), and gives
/// the court where the match id does not.
pub fn read(input: impl std::io::Read, source: &str) -> Result<Read, ReadError> {
    let mut reader = csv::ReaderBuilder::new().flexible(true).from_reader(input);
    let layout = Layout::of(reader.headers()?)?;
    let mut out = Read::default();
    for (n, record) in reader.records().enumerate() {
        let record = record?;
        let line = record.position().map_or(n as u64 + 2, |p| p.line());
        let field = |i: Option<usize>| i.and_then(|i| record.get(i)).map(str::trim);
        let match_id = field(layout.match_id)
            .filter(|m| !m.is_empty())
            .unwrap_or(source);
        let id = format!("{match_id}/{}", field(layout.point).unwrap_or("?"));
        let skip = |reason: String| Skipped {
            line,
            id: id.clone(),
            reason,
        };
        match serve_of(&record, &layout, &id, match_id, source) {
            Ok(serve) => out.serves.push(serve),
            Err(reason) => out.skipped.push(skip(reason)),
        }
    }
    Ok(out)
}

fn serve_of(
    record: &csv::StringRecord,
    layout: &Layout,
    id: &str,
    match_id: &str,
    source: &str,
) -> Result<TrackedServe, String> {
    let speed_kmh = number(record.get(layout.speed_kmh).unwrap_or(""))
        .map_err(|e| format!("speed: {e}"))?
        .filter(|v| *v > 0.0)
        .ok_or("no radar speed (a fault, or not measured)")?;
    let impact = point(record, layout.impact)
        .map_err(|e| format!("impact: {e}"))?
        .ok_or("no impact point")?;
    let frame = HawkEyeFrame::of_impact(impact.x);
    let optional = |at: Option<[usize; 3]>, what: &str| -> Result<Option<DVec3>, String> {
        match at {
            Some(at) => Ok(point(record, at)
                .map_err(|e| format!("{what}: {e}"))?
                .map(|p| frame.world_from_hawkeye(p))),
            None => Ok(None),
        }
    };
    let serve_number = layout
        .serve_number
        .and_then(|i| record.get(i))
        .and_then(|s| s.trim().parse::<u8>().ok())
        .filter(|n| (1..=2).contains(n));
    let text_of = |at: Option<usize>| {
        at.and_then(|i| record.get(i))
            .map(str::trim)
            .filter(|t| !t.is_empty() && !t.eq_ignore_ascii_case("na"))
    };
    Ok(TrackedServe {
        id: id.to_owned(),
        court: CourtKind::of_event(match_id).or_else(|| CourtKind::of_event(source)),
        serve_number,
        server: text_of(layout.server).map(str::to_owned),
        side: text_of(layout.side).and_then(CourtSide::of_courtvision),
        speed_mps: speed_kmh / 3.6,
        impact_m: frame.world_from_hawkeye(impact),
        net_m: optional(layout.net, "net")?,
        bounce_m: optional(layout.bounce, "bounce")?,
        return_m: optional(layout.return_contact, "return")?,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    const COMPACT: &str = "\
match,point,serve_num,court_side,speed_kph,serve_type,rally_length,is_ace,spin_rpm_last_shot,hit_x,hit_y,hit_z,net_x,net_y,net_z,bounce_x,bounce_y,bounce_z,ret_x,ret_y,ret_z
atp_australian_open_2020MS701,1_10_8_1,1,AdCourt,187.0,Slice,2,0,NA,-11.483,1.302,2.908,0.0,-2.209,1.136,5.207,-3.625,0.032,12.55,-5.365,1.128
wta_roland_garros_2020WS214,1_5_9_1,2,DeuceCourt,0,Flat,2,0,1595.61,11.272,0.912,2.656,0.0,-0.24,1.024,-4.841,-0.778,0.03,,,
";

    #[test]
    fn compact_rows_become_serves_in_our_frame() {
        let read = read(COMPACT.as_bytes(), "serves").unwrap();
        assert_eq!(read.serves.len(), 1);
        let s = &read.serves[0];
        assert_eq!(s.id, "atp_australian_open_2020MS701/1_10_8_1");
        assert_eq!(s.court, Some(CourtKind::Hard));
        assert_eq!(s.serve_number, Some(1));
        assert!((s.speed_mps - 187.0 / 3.6).abs() < 1e-12);
        assert!((s.impact_m - DVec3::new(-1.302, 0.402, 2.908)).length() < 1e-9);
        assert!((s.net_m.unwrap() - DVec3::new(2.209, 11.885, 1.136)).length() < 1e-9);
        assert!((s.bounce_m.unwrap() - DVec3::new(3.625, 17.092, 0.032)).length() < 1e-9);
        assert!((s.return_m.unwrap() - DVec3::new(5.365, 24.435, 1.128)).length() < 1e-9);
        // The fault is listed with its reason, not dropped.
        assert_eq!(read.skipped.len(), 1);
        assert_eq!(read.skipped[0].line, 3);
        assert!(read.skipped[0].reason.contains("no radar speed"));
    }

    #[test]
    fn match_file_columns_are_found_by_name_in_any_order() {
        let text = "\
x_serve_bounce,point_ID,serve_speed_kph,extra,z_ball_serve_impact,y_ball_serve_impact,x_ball_serve_impact,y_serve_bounce,z_serve_bounce,serve_num
7.011,1_1_1_1,190 KPH,whatever,2.819,-0.293,-11.405,1.07,0.033,1
";
        let read = read(text.as_bytes(), "atp_roland_garros_2020SM001_pbp").unwrap();
        assert_eq!(read.serves.len(), 1, "{:?}", read.skipped);
        let s = &read.serves[0];
        assert_eq!(s.id, "atp_roland_garros_2020SM001_pbp/1_1_1_1");
        assert_eq!(s.court, Some(CourtKind::Clay));
        assert!((s.speed_mps - 190.0 / 3.6).abs() < 1e-12);
        assert!((s.bounce_m.unwrap() - DVec3::new(-1.07, 18.896, 0.033)).length() < 1e-9);
        assert_eq!(s.net_m, None);
        assert_eq!(s.return_m, None);
    }

    #[test]
    fn a_file_without_the_impact_columns_is_refused_by_name() {
        let error = read("point,speed_kph\n1,180\n".as_bytes(), "x").unwrap_err();
        assert_eq!(
            error.to_string(),
            "no column hit_x (a CourtVision file names it so; accepted: hit_x or x_ball_serve_impact)"
        );
    }

    #[test]
    fn a_bad_number_names_its_point() {
        let text = "point,speed_kph,hit_x,hit_y,hit_z\n1,180,-11,0.5,tall\n";
        let read = read(text.as_bytes(), "x").unwrap();
        assert_eq!(read.skipped[0].reason, "impact: 'tall' is not a number");
    }
}
