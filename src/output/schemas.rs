//! JSON schemas embedded in coopnav's MCAP files.
//!
//! The `foxglove.*` schemas describe Foxglove's well-known message types field for field (names,
//! JSON types, required fields and enum values as Foxglove defines them), so that Foxglove's
//! panels recognise the messages by schema name and any JSON-schema validator can check them.
//! The `coopnav.*` schemas describe coopnav's own messages. Every schema is a JSON Schema
//! (draft 2020-12 compatible) object built here, so the bytes embedded in a file are the same on
//! every run.
use serde_json::{json, Value};

/// `{sec, nsec}` time as Foxglove writes it in JSON.
fn time(description: &str) -> Value {
    json!({
        "type": "object",
        "title": "time",
        "description": description,
        "properties": {
            "sec": {"type": "integer", "minimum": 0},
            "nsec": {"type": "integer", "minimum": 0, "maximum": 999_999_999}
        },
        "required": ["sec", "nsec"]
    })
}

/// `{sec, nsec}` duration (seconds may be negative).
fn duration(description: &str) -> Value {
    json!({
        "type": "object",
        "title": "duration",
        "description": description,
        "properties": {
            "sec": {"type": "integer"},
            "nsec": {"type": "integer", "minimum": 0, "maximum": 999_999_999}
        },
        "required": ["sec", "nsec"]
    })
}

fn xyz(title: &str, description: &str) -> Value {
    json!({
        "title": title,
        "description": description,
        "type": "object",
        "properties": {
            "x": {"type": "number"},
            "y": {"type": "number"},
            "z": {"type": "number"}
        },
        "required": ["x", "y", "z"]
    })
}

fn quaternion(description: &str) -> Value {
    json!({
        "title": "foxglove.Quaternion",
        "description": description,
        "type": "object",
        "properties": {
            "x": {"type": "number"},
            "y": {"type": "number"},
            "z": {"type": "number"},
            "w": {"type": "number"}
        },
        "required": ["x", "y", "z", "w"]
    })
}

fn pose(description: &str) -> Value {
    json!({
        "title": "foxglove.Pose",
        "description": description,
        "type": "object",
        "properties": {
            "position": xyz("foxglove.Vector3", "position (m)"),
            "orientation": quaternion("orientation")
        },
        "required": ["position", "orientation"]
    })
}

fn color(description: &str) -> Value {
    json!({
        "title": "foxglove.Color",
        "description": description,
        "type": "object",
        "properties": {
            "r": {"type": "number"},
            "g": {"type": "number"},
            "b": {"type": "number"},
            "a": {"type": "number"}
        },
        "required": ["r", "g", "b", "a"]
    })
}

fn key_values(description: &str) -> Value {
    json!({
        "type": "array",
        "description": description,
        "items": {
            "title": "foxglove.KeyValuePair",
            "type": "object",
            "properties": {"key": {"type": "string"}, "value": {"type": "string"}},
            "required": ["key", "value"]
        }
    })
}

fn enum_of(title: &str, description: &str, values: &[(&str, i64)]) -> Value {
    let one_of: Vec<Value> = values
        .iter()
        .map(|(name, v)| json!({"title": name, "const": v}))
        .collect();
    json!({"title": title, "description": description, "oneOf": one_of})
}

/// `foxglove.LocationFix`: a geodetic fix with an ENU covariance.
pub fn location_fix() -> Value {
    json!({
        "title": "foxglove.LocationFix",
        "description": "A GNSS fix: latitude and longitude in degrees, altitude in metres, ENU covariance (m^2)",
        "type": "object",
        "properties": {
            "timestamp": time("time of the fix"),
            "frame_id": {"type": "string", "description": "frame of the receiver"},
            "latitude": {"type": "number", "description": "deg"},
            "longitude": {"type": "number", "description": "deg"},
            "altitude": {"type": "number", "description": "m above the WGS-84 ellipsoid"},
            "position_covariance": {
                "type": "array",
                "items": {"type": "number"},
                "minItems": 9,
                "maxItems": 9,
                "description": "East, North, Up covariance (m^2), row-major"
            },
            "position_covariance_type": enum_of(
                "foxglove.PositionCovarianceType",
                "how the covariance is known",
                &[("UNKNOWN", 0), ("APPROXIMATED", 1), ("DIAGONAL_KNOWN", 2), ("KNOWN", 3)]
            ),
            "heading": {"type": "number", "description": "rad, clockwise from north"},
            "velocity": xyz("foxglove.Vector3", "ENU velocity (m/s)"),
            "color": color("display colour"),
            "metadata": key_values("user metadata")
        },
        "required": ["timestamp", "frame_id", "latitude", "longitude", "altitude",
                     "position_covariance", "position_covariance_type"]
    })
}

/// `foxglove.PoseInFrame`: a pose in a named frame.
pub fn pose_in_frame() -> Value {
    json!({
        "title": "foxglove.PoseInFrame",
        "description": "A timestamped pose in a reference frame",
        "type": "object",
        "properties": {
            "timestamp": time("time of the pose"),
            "frame_id": {"type": "string"},
            "pose": pose("pose in frame_id")
        },
        "required": ["timestamp", "frame_id", "pose"]
    })
}

/// `foxglove.FrameTransform`: the pose of a child frame in its parent.
pub fn frame_transform() -> Value {
    json!({
        "title": "foxglove.FrameTransform",
        "description": "Position and orientation of child_frame_id in parent_frame_id",
        "type": "object",
        "properties": {
            "timestamp": time("time of the transform"),
            "parent_frame_id": {"type": "string"},
            "child_frame_id": {"type": "string"},
            "translation": xyz("foxglove.Vector3", "child origin in the parent frame (m)"),
            "rotation": quaternion("child orientation in the parent frame")
        },
        "required": ["timestamp", "parent_frame_id", "child_frame_id", "translation", "rotation"]
    })
}

fn line_primitive() -> Value {
    json!({
        "title": "foxglove.LinePrimitive",
        "description": "Points connected by lines",
        "type": "object",
        "properties": {
            "type": enum_of("foxglove.LineType", "how points are joined",
                            &[("LINE_STRIP", 0), ("LINE_LOOP", 1), ("LINE_LIST", 2)]),
            "pose": pose("origin of the points"),
            "thickness": {"type": "number"},
            "scale_invariant": {"type": "boolean"},
            "points": {"type": "array", "items": xyz("foxglove.Point3", "point (m)")},
            "color": color("colour of the whole line"),
            "colors": {"type": "array", "items": color("per-point colour")},
            "indices": {"type": "array", "items": {"type": "integer", "minimum": 0}}
        },
        "required": ["type", "pose", "thickness", "scale_invariant", "points", "color",
                     "colors", "indices"]
    })
}

/// `foxglove.SceneUpdate`: entities added to (and deleted from) a 3D scene. The line primitive
/// is described in full; the other primitive lists (coopnav writes them empty) as arrays of
/// objects.
pub fn scene_update() -> Value {
    let objects = json!({"type": "array", "items": {"type": "object"}});
    json!({
        "title": "foxglove.SceneUpdate",
        "description": "An update to the entities of a 3D scene",
        "type": "object",
        "properties": {
            "deletions": {
                "type": "array",
                "items": {
                    "title": "foxglove.SceneEntityDeletion",
                    "type": "object",
                    "properties": {
                        "timestamp": time("entities older than this are deleted"),
                        "type": enum_of("foxglove.SceneEntityDeletionType", "what to delete",
                                        &[("MATCHING_ID", 0), ("ALL", 1)]),
                        "id": {"type": "string"}
                    },
                    "required": ["timestamp", "type", "id"]
                }
            },
            "entities": {
                "type": "array",
                "items": {
                    "title": "foxglove.SceneEntity",
                    "type": "object",
                    "properties": {
                        "timestamp": time("time of the entity"),
                        "frame_id": {"type": "string"},
                        "id": {"type": "string"},
                        "lifetime": duration("0 = forever"),
                        "frame_locked": {"type": "boolean"},
                        "metadata": key_values("entity metadata"),
                        "arrows": objects,
                        "cubes": objects,
                        "spheres": objects,
                        "cylinders": objects,
                        "lines": {"type": "array", "items": line_primitive()},
                        "triangles": objects,
                        "texts": objects,
                        "models": objects
                    },
                    "required": ["timestamp", "frame_id", "id", "lifetime", "frame_locked",
                                 "metadata", "arrows", "cubes", "spheres", "cylinders", "lines",
                                 "triangles", "texts", "models"]
                }
            }
        },
        "required": ["deletions", "entities"]
    })
}

/// `coopnav.VehicleState`: what an estimate holds beyond a fix.
pub fn vehicle_state() -> Value {
    let num = json!({"type": "number"});
    json!({
        "title": "coopnav.VehicleState",
        "description": "One vehicle's estimated state at one epoch, in the map's net frame",
        "type": "object",
        "properties": {
            "timestamp": time("epoch (UTC)"),
            "vehicle": {"type": "string", "description": "vehicle id (RINEX MARKER NAME)"},
            "frame_id": {"type": "string", "description": "frame of position and velocity"},
            "gps_week": {"type": "integer"},
            "gps_tow_s": {"type": "number", "description": "GPS seconds of week"},
            "position_m": xyz("coopnav.Position", "net x, y and height (m)"),
            "velocity_mps": {
                "type": "object",
                "description": "horizontal velocity east, north (m/s)",
                "properties": {"east": num, "north": num},
                "required": ["east", "north"]
            },
            "clock_bias_m": {"type": "number"},
            "clock_drift_mps": {"type": "number"},
            "covariance_xy_m2": {
                "type": "array", "items": num, "minItems": 4, "maxItems": 4,
                "description": "horizontal covariance [xx, xy, yx, yy] (m^2)"
            },
            "lane": {"type": ["string", "null"], "description": "lane id, or null off the map"},
            "diagnostics": {
                "type": "object",
                "properties": {
                    "used_sats": {"type": "integer", "minimum": 0},
                    "rejected_sats": {"type": "number", "minimum": 0,
                                      "description": "rejected pseudo-ranges (mean over particles)"},
                    "effective_sample_size": {"type": ["number", "null"]},
                    "reseeded": {"type": "boolean"},
                    "uses_truth": {"type": "boolean"},
                    "excluded_prns": {
                        "type": "array", "items": sat(),
                        "description": "satellites fault detection left out of the vehicle's single-receiver fix at this epoch"
                    }
                },
                "required": ["used_sats", "rejected_sats", "effective_sample_size", "reseeded",
                             "uses_truth", "excluded_prns"]
            }
        },
        "required": ["timestamp", "vehicle", "frame_id", "gps_week", "gps_tow_s", "position_m",
                     "velocity_mps", "clock_bias_m", "clock_drift_mps", "covariance_xy_m2",
                     "lane", "diagnostics"]
    })
}

/// A satellite in a `prn` field: a GPS satellite as its PRN, any other as its RINEX id.
fn sat() -> Value {
    json!({
        "type": ["integer", "string"], "minimum": 1, "maximum": 99, "pattern": "^[EG][0-9]{2}$",
        "description": "GPS satellite: its PRN (5); other systems: RINEX id (E05)"
    })
}

/// `coopnav.CommonBias`: the per-satellite common-bias estimates of one epoch.
pub fn common_bias() -> Value {
    json!({
        "title": "coopnav.CommonBias",
        "description": "Estimated common pseudo-range bias per satellite at one epoch",
        "type": "object",
        "properties": {
            "timestamp": time("epoch (UTC)"),
            "gps_week": {"type": "integer"},
            "gps_tow_s": {"type": "number"},
            "satellites": {
                "type": "array",
                "items": {
                    "type": "object",
                    "properties": {
                        "prn": sat(),
                        "bias_m": {"type": "number"},
                        "sigma_m": {"type": "number", "minimum": 0}
                    },
                    "required": ["prn", "bias_m", "sigma_m"]
                }
            }
        },
        "required": ["timestamp", "gps_week", "gps_tow_s", "satellites"]
    })
}

/// `coopnav.EstimateError`: the estimate minus the truth in the map plane at one epoch.
pub fn estimate_error() -> Value {
    json!({
        "title": "coopnav.EstimateError",
        "description": "Estimated minus true position in the map plane (net x east, y north) at one epoch",
        "type": "object",
        "properties": {
            "timestamp": time("epoch (UTC)"),
            "east_m": {"type": "number"},
            "north_m": {"type": "number"},
            "horizontal_m": {"type": "number", "minimum": 0}
        },
        "required": ["timestamp", "east_m", "north_m", "horizontal_m"]
    })
}

/// `coopnav.SatelliteDiagnostics` (`/diagnostics/satellites`): every satellite of one
/// vehicle epoch with its residual against the estimate and the estimator's decision
/// ([`crate::estimate::diagnostics`]).
pub fn satellite_diagnostics() -> Value {
    json!({
        "title": "coopnav.SatelliteDiagnostics",
        "description": "Per satellite of one vehicle epoch: azimuth, elevation, C/N0, pseudo-range residual against the estimate, and whether the estimator used or rejected it",
        "type": "object",
        "properties": {
            "timestamp": time("epoch (UTC)"),
            "gps_week": {"type": "integer"},
            "gps_tow_s": {"type": "number"},
            "satellites": {
                "type": "array",
                "items": {
                    "type": "object",
                    "properties": {
                        "sat": {"type": "string", "description": "satellite, e.g. G05"},
                        "azimuth_deg": {"type": "number", "minimum": 0, "maximum": 360},
                        "elevation_deg": {"type": "number", "minimum": -90, "maximum": 90},
                        "snr_dbhz": {"type": ["number", "null"], "description": "C/N0 (S1C), null where not recorded"},
                        "residual_m": {"type": "number", "description": "corrected pseudo-range minus range, clock and common bias of the estimate"},
                        "used_share": {"type": "number", "minimum": 0, "maximum": 1, "description": "weight share of the estimate that used the pseudo-range"},
                        "status": {"enum": ["used", "rejected", "masked"]}
                    },
                    "required": ["sat", "azimuth_deg", "elevation_deg", "snr_dbhz", "residual_m", "used_share", "status"]
                }
            }
        },
        "required": ["timestamp", "gps_week", "gps_tow_s", "satellites"]
    })
}

/// `coopnav.Dop` (`/diagnostics/dop`): dilutions of precision and satellite counts of one
/// vehicle epoch.
pub fn dop() -> Value {
    let dop = |d: &str| json!({"type": ["number", "null"], "minimum": 0, "description": d});
    json!({
        "title": "coopnav.Dop",
        "description": "Dilutions of precision of the satellites used (null with fewer than four) and satellite counts of one vehicle epoch",
        "type": "object",
        "properties": {
            "timestamp": time("epoch (UTC)"),
            "gps_week": {"type": "integer"},
            "gps_tow_s": {"type": "number"},
            "sats_in_view": {"type": "integer", "minimum": 0},
            "sats_used": {"type": "integer", "minimum": 0},
            "sats_rejected": {"type": "integer", "minimum": 0},
            "sats_masked": {"type": "integer", "minimum": 0},
            "gdop": dop("geometric"),
            "pdop": dop("position"),
            "hdop": dop("horizontal"),
            "vdop": dop("vertical")
        },
        "required": ["timestamp", "gps_week", "gps_tow_s", "sats_in_view", "sats_used", "sats_rejected", "sats_masked", "gdop", "pdop", "hdop", "vdop"]
    })
}
