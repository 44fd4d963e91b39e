//! The one error type of the API: every failure is a status and
//! `{"error": "..."}` naming the field or what is wrong.

use axum::http::StatusCode;
use axum::response::{IntoResponse, Response};
use axum::Json;
use serde_json::json;

/// Why a request failed.
#[derive(Debug, thiserror::Error)]
pub enum ApiError {
    /// The body is not the JSON the endpoint takes (syntax, an unknown or
    /// missing field, a number out of range); the message names the field.
    #[error("{0}")]
    BadRequest(String),
    /// The body is larger than [`crate::BODY_LIMIT`].
    #[error("the request body is larger than {} bytes", crate::BODY_LIMIT)]
    TooLarge,
    /// No such page or endpoint.
    #[error("no such endpoint: {0}")]
    NotFound(String),
    /// The endpoint exists but not for this method.
    #[error("{0}: method not allowed (the API's endpoints are in docs/studio.md)")]
    NotAllowed(String),
    /// The server could not finish the work (a worker thread died).
    #[error("internal error: {0}")]
    Internal(String),
}

impl ApiError {
    fn status(&self) -> StatusCode {
        match self {
            ApiError::BadRequest(_) => StatusCode::BAD_REQUEST,
            ApiError::TooLarge => StatusCode::PAYLOAD_TOO_LARGE,
            ApiError::NotFound(_) => StatusCode::NOT_FOUND,
            ApiError::NotAllowed(_) => StatusCode::METHOD_NOT_ALLOWED,
            ApiError::Internal(_) => StatusCode::INTERNAL_SERVER_ERROR,
        }
    }
}

impl IntoResponse for ApiError {
    fn into_response(self) -> Response {
        (self.status(), Json(json!({ "error": self.to_string() }))).into_response()
    }
}

impl From<whipple_model::params::ParameterError> for ApiError {
    fn from(e: whipple_model::params::ParameterError) -> ApiError {
        ApiError::BadRequest(e.to_string())
    }
}

impl From<whipple_report::SourceError> for ApiError {
    fn from(e: whipple_report::SourceError) -> ApiError {
        ApiError::BadRequest(e.to_string())
    }
}

impl From<whipple_report::ReportError> for ApiError {
    fn from(e: whipple_report::ReportError) -> ApiError {
        ApiError::BadRequest(e.to_string())
    }
}

impl From<whipple_explore::sweep::SpecError> for ApiError {
    fn from(e: whipple_explore::sweep::SpecError) -> ApiError {
        ApiError::BadRequest(e.to_string())
    }
}

impl From<whipple_dynamics::DynamicsError> for ApiError {
    /// The dynamics name the command line's option (`--speed: ...`); the
    /// request's field has the option's name without the dashes.
    fn from(e: whipple_dynamics::DynamicsError) -> ApiError {
        let message = e.to_string();
        ApiError::BadRequest(message.strip_prefix("--").unwrap_or(&message).to_owned())
    }
}
