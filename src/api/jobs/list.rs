//! The job list, `GET /v1/plans`: a tenant's jobs newest first, one page at a time.
//!
//! Pages are keyed, not numbered: the cursor names the last job of a page by (submission time, id),
//! and the next page is every job below it in that order, read through the store's index on
//! (tenant, submitted_at_ms, id), so a page costs the same however deep it is and a job submitted
//! meanwhile never shifts one. An item is the job's view with `result` replaced by its summary: the
//! result without any of its arrays (waypoints, convergence, stages, segments …), written once
//! when the job ends.

use super::store::{ListQuery, Record};
use super::{JobFields, JobState, JobStatus, Jobs};
use crate::api::auth::Caller;
use crate::api::error::ApiError;
use serde::{Deserialize, Serialize};
use utoipa::ToSchema;

/// Items per page without `limit`.
const DEFAULT_LIMIT: usize = 20;
/// The largest `limit`.
pub const MAX_LIMIT: usize = 100;

/// Query of `GET /v1/plans`.
#[derive(Debug, Default, Deserialize, utoipa::IntoParams)]
#[into_params(parameter_in = Query)]
#[serde(deny_unknown_fields)]
pub struct ListParams {
    /// Items per page, 1 to 100 (default 20).
    #[param(minimum = 1, maximum = 100)]
    pub limit: Option<u64>,
    /// The `next` of the previous page (repeat the same filters with it).
    pub cursor: Option<String>,
    /// Only jobs with this status.
    #[param(value_type = Option<JobStatus>)]
    pub status: Option<String>,
    /// Only jobs submitted after this time: RFC 3339 (`2026-12-18T09:30:00Z`) or ms since the Unix
    /// epoch.
    pub created_after: Option<String>,
    /// Only jobs submitted before this time (as `created_after`).
    pub created_before: Option<String>,
}

/// One job in the list: its view, with the result's summary in place of the result.
#[derive(Clone, Debug, Serialize, ToSchema)]
pub struct JobListItem {
    /// The job.
    #[serde(flatten)]
    pub job: JobFields,
    /// The result without its arrays (its numbers, flags and objects: length, cost, energy,
    /// verification, coverage and sortie totals …), once the job ended with one. Jobs stored by a
    /// build before the job list show null here; their own view has the result.
    pub result: Option<serde_json::Value>,
}

/// One page of jobs.
#[derive(Clone, Debug, Serialize, ToSchema)]
pub struct JobPage {
    /// Newest first.
    pub items: Vec<JobListItem>,
    /// The cursor of the next page (pass it as `?cursor=`), or null on the last one.
    pub next: Option<String>,
}

/// `result` without any of its arrays, at every depth: what the list shows of a result.
pub fn summary(result: &impl Serialize) -> Option<String> {
    fn strip(v: &mut serde_json::Value) {
        if let serde_json::Value::Object(m) = v {
            m.retain(|_, x| !x.is_array());
            m.values_mut().for_each(strip);
        }
    }
    let mut v = serde_json::to_value(result).ok()?;
    strip(&mut v);
    serde_json::to_string(&v).ok()
}

impl ListParams {
    /// The store's query for `owner`, or a 400 naming the parameter.
    pub fn query(&self, owner: Option<&str>) -> Result<ListQuery, ApiError> {
        let limit = match self.limit {
            None => DEFAULT_LIMIT,
            Some(n) if (1..=MAX_LIMIT as u64).contains(&n) => n as usize,
            Some(n) => {
                return Err(bad(format!(
                    "limit = {n} must be between 1 and {MAX_LIMIT}"
                )))
            }
        };
        let status = (self.status.as_deref())
            .map(|s| {
                JobStatus::parse(s).ok_or_else(|| bad(format!("status = {s:?} is not one of queued, running, succeeded, failed, cancelled")))
            })
            .transpose()?;
        Ok(ListQuery {
            owner: owner.map(str::to_string),
            status,
            after_ms: time_param("created_after", self.created_after.as_deref())?,
            before_ms: time_param("created_before", self.created_before.as_deref())?,
            below: self.cursor.as_deref().map(decode_cursor).transpose()?,
            limit,
        })
    }
}

fn bad(detail: String) -> ApiError {
    ApiError::BadParameter(detail)
}

/// The cursor after the job submitted at `t` with `id`: the time's bits in hex, a dot, the id.
fn cursor_of(t: f64, id: &str) -> String {
    format!("{:016x}.{id}", t.to_bits())
}

fn decode_cursor(c: &str) -> Result<(f64, String), ApiError> {
    let parsed = c.split_once('.').and_then(|(t, id)| {
        let bits = u64::from_str_radix(t, 16).ok().filter(|_| t.len() == 16)?;
        let t = f64::from_bits(bits);
        (t.is_finite() && !id.is_empty() && id.len() <= 64).then(|| (t, id.to_string()))
    });
    parsed.ok_or_else(|| {
        bad("cursor is not a cursor this service gave (pass a page's `next` as it is)".into())
    })
}

/// A time parameter: RFC 3339 or ms since the Unix epoch.
fn time_param(name: &str, v: Option<&str>) -> Result<Option<f64>, ApiError> {
    let Some(v) = v else { return Ok(None) };
    let ms = v
        .parse::<f64>()
        .ok()
        .filter(|x| x.is_finite())
        .or_else(|| rfc3339_ms(v));
    ms.map(Some).ok_or_else(|| {
        bad(format!("{name} = {v:?} is neither an RFC 3339 time (2026-12-18T09:30:00Z) nor ms since the Unix epoch"))
    })
}

/// ms since the Unix epoch of an RFC 3339 date-time (`T` or space, fraction optional, `Z` or an
/// offset).
pub fn rfc3339_ms(s: &str) -> Option<f64> {
    let b = s.as_bytes();
    let num = |r: std::ops::Range<usize>| -> Option<i64> {
        let t = s.get(r)?;
        t.bytes()
            .all(|c| c.is_ascii_digit())
            .then(|| t.parse().ok())?
    };
    if b.len() < 20
        || b[4] != b'-'
        || b[7] != b'-'
        || !matches!(b[10], b'T' | b't' | b' ')
        || b[13] != b':'
        || b[16] != b':'
    {
        return None;
    }
    let (y, mo, d) = (num(0..4)?, num(5..7)?, num(8..10)?);
    let (h, mi, sec) = (num(11..13)?, num(14..16)?, num(17..19)?);
    let mut i = 19;
    let mut frac = 0.0;
    if b[i] == b'.' {
        let start = i + 1;
        i = start;
        while i < b.len() && b[i].is_ascii_digit() {
            i += 1;
        }
        frac = format!("0.{}", s.get(start..i).filter(|f| !f.is_empty())?)
            .parse()
            .ok()?;
    }
    let offset_min = match s.get(i..)? {
        "Z" | "z" => 0,
        o if o.len() == 6 && matches!(&o[..1], "+" | "-") && &o[3..4] == ":" => {
            let m = num(i + 1..i + 3)? * 60 + num(i + 4..i + 6)?;
            if &o[..1] == "-" {
                -m
            } else {
                m
            }
        }
        _ => return None,
    };
    let leap = |y: i64| (y % 4 == 0 && y % 100 != 0) || y % 400 == 0;
    let days_in = [
        31,
        if leap(y) { 29 } else { 28 },
        31,
        30,
        31,
        30,
        31,
        31,
        30,
        31,
        30,
        31,
    ];
    if !(1..=12).contains(&mo)
        || d < 1
        || d > days_in[mo as usize - 1]
        || h > 23
        || mi > 59
        || sec > 60
    {
        return None;
    }
    let days = days_from_civil(y, mo, d);
    let secs = days * 86_400 + h * 3600 + mi * 60 + sec - offset_min * 60;
    Some((secs as f64 + frac) * 1e3)
}

/// Days from 1970-01-01 to the proleptic Gregorian date (Howard Hinnant's `days_from_civil`).
fn days_from_civil(y: i64, m: i64, d: i64) -> i64 {
    let y = if m <= 2 { y - 1 } else { y };
    let era = y.div_euclid(400);
    let yoe = y - era * 400;
    let doy = (153 * (m + if m > 2 { -3 } else { 9 }) + 2) / 5 + d - 1;
    let doe = yoe * 365 + yoe / 4 - yoe / 100 + doy;
    era * 146_097 + doe - 719_468
}

impl Jobs {
    /// One page of `caller`'s jobs, newest first.
    pub async fn list(&self, caller: &Caller, p: &ListParams) -> Result<JobPage, ApiError> {
        let mut q = p.query(caller.tenant())?;
        q.limit += 1; // one more tells whether there is a next page
        let mut rows = self.store.list(&q).await.map_err(|e| {
            self.store_failed("list", &e, 0);
            super::service::store_down()
        })?;
        let next = (rows.len() == q.limit).then(|| {
            rows.truncate(q.limit - 1);
            rows.last().map(|r| cursor_of(r.submitted_at_ms, &r.id))
        });
        let mut items = Vec::with_capacity(rows.len());
        for r in rows {
            items.push(self.list_item(r).await?);
        }
        Ok(JobPage {
            items,
            next: next.flatten(),
        })
    }

    async fn list_item(&self, r: Record) -> Result<JobListItem, ApiError> {
        let (algorithm, seed) = match r.label.clone() {
            Some(l) => l,
            // Stored before the job list: the request says.
            None => match self.spec_of(&r.id).await? {
                Some(s) => (
                    s.planner.algorithm.algorithm.name().to_string(),
                    s.planner.seed,
                ),
                None => (String::new(), 0),
            },
        };
        let result = (r.summary.as_deref()).and_then(|t| serde_json::from_str(t).ok());
        Ok(JobListItem {
            job: JobFields::of(&r.id, &JobState::of(&r), &algorithm, seed),
            result,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rfc3339_times_read_as_the_unix_epoch_counts_them() {
        assert_eq!(rfc3339_ms("1970-01-01T00:00:00Z"), Some(0.0));
        assert_eq!(
            rfc3339_ms("2026-12-18T09:30:00Z"),
            Some(1_797_586_200_000.0)
        );
        assert_eq!(
            rfc3339_ms("2026-12-18T10:30:00+01:00"),
            Some(1_797_586_200_000.0)
        );
        assert_eq!(
            rfc3339_ms("2000-02-29T00:00:00.25z"),
            Some(951_782_400_250.0)
        );
        assert_eq!(rfc3339_ms("1969-12-31 23:59:59-00:00"), Some(-1000.0));
        for bad in [
            "2026-02-29T00:00:00Z",
            "2026-12-18T24:00:00Z",
            "2026-12-18",
            "2026-12-18T09:30:00",
            "2026-12-18T09:30:00.Z",
            "2026-12-18T09:30:00+0100",
            "２026-12-18T09:30:00Z",
        ] {
            assert_eq!(rfc3339_ms(bad), None, "{bad}");
        }
    }

    #[test]
    fn bad_list_parameters_are_400s_naming_the_parameter() {
        let q = |p: ListParams| match p.query(None) {
            Err(ApiError::BadParameter(d)) => d,
            other => panic!("{other:?}"),
        };
        let cases = [
            (
                ListParams {
                    limit: Some(0),
                    ..Default::default()
                },
                "limit",
            ),
            (
                ListParams {
                    limit: Some(101),
                    ..Default::default()
                },
                "limit",
            ),
            (
                ListParams {
                    status: Some("done".into()),
                    ..Default::default()
                },
                "status",
            ),
            (
                ListParams {
                    created_after: Some("yesterday".into()),
                    ..Default::default()
                },
                "created_after",
            ),
            (
                ListParams {
                    created_before: Some("NaN".into()),
                    ..Default::default()
                },
                "created_before",
            ),
            (
                ListParams {
                    cursor: Some("abc".into()),
                    ..Default::default()
                },
                "cursor",
            ),
            (
                ListParams {
                    cursor: Some("7ff0000000000000.x".into()),
                    ..Default::default()
                },
                "cursor",
            ),
        ];
        for (p, name) in cases {
            let d = q(p);
            assert!(d.starts_with(name), "{d}");
        }
    }

    #[test]
    fn a_cursor_reads_back_as_the_job_it_was_made_from() {
        let (t, id) = (1_797_586_200_000.125, "0b6f-x");
        assert_eq!(
            decode_cursor(&cursor_of(t, id)).unwrap(),
            (t, id.to_string())
        );
    }

    #[test]
    fn the_summary_drops_every_array_and_keeps_the_rest() {
        let v = serde_json::json!({"waypoints": [[0, 0, 0]], "length_m": 3.5, "cost": {"total": 1.0, "parts": [1]}, "feasible": true});
        let s: serde_json::Value = serde_json::from_str(&summary(&v).unwrap()).unwrap();
        assert_eq!(
            s,
            serde_json::json!({"length_m": 3.5, "cost": {"total": 1.0}, "feasible": true})
        );
    }
}
