#![warn(missing_docs)]
//! whipple studio: a local web server and the page it serves, for studying
//! a bicycle design in the browser. The page (plain HTML, CSS and
//! JavaScript, embedded in the binary) calls a small JSON API
//! (`docs/studio.md`) whose handlers only parse, call the crates below
//! (`whipple-model`, `whipple-explore`, `whipple-report`,
//! `whipple-dynamics`) and format, so
//! every number is the one the command line prints.
//!
//! ```
//! # tokio::runtime::Runtime::new().unwrap().block_on(async {
//! use tower::ServiceExt;
//! let request = axum::http::Request::get("/api/catalogue").body(axum::body::Body::empty()).unwrap();
//! let response = whipple_studio::router().oneshot(request).await.unwrap();
//! assert_eq!(response.status(), 200);
//! # });
//! ```

mod api;
mod body;
mod catalogue;
mod error;
mod fields;
mod motion;

pub use api::MAX_MAP_CELLS;
pub use error::ApiError;
pub use motion::{MAX_FREQUENCIES, MAX_MODE_SPEEDS, MAX_SAMPLES};

use axum::extract::DefaultBodyLimit;
use axum::http::{header, Method, Uri};
use axum::response::IntoResponse;
use axum::routing::{get, post};
use axum::Router;
use std::future::Future;
use std::net::SocketAddr;

/// The largest request body, in bytes (1 MiB); a larger one is answered 413.
pub const BODY_LIMIT: usize = 1 << 20;

const INDEX: &str = include_str!("../assets/index.html");
const SCRIPT: &str = include_str!("../assets/app.js");
const STYLE: &str = include_str!("../assets/style.css");

/// The page, the API and the size limit.
pub fn router() -> Router {
    let asset = |mime: &'static str, text: &'static str| {
        get(move || async move { ([(header::CONTENT_TYPE, mime)], text) })
    };
    Router::new()
        .route("/", asset("text/html; charset=utf-8", INDEX))
        .route("/app.js", asset("text/javascript; charset=utf-8", SCRIPT))
        .route("/style.css", asset("text/css; charset=utf-8", STYLE))
        .route("/api/catalogue", get(api::designs))
        .route("/api/analyse", post(api::analyse))
        .route("/api/map", post(api::map))
        .route("/api/parse", post(api::parse))
        .route("/api/modes", post(motion::modes))
        .route("/api/response", post(motion::response))
        .route("/api/simulate", post(motion::simulate))
        .fallback(not_found)
        .method_not_allowed_fallback(not_allowed)
        .layer(DefaultBodyLimit::max(BODY_LIMIT))
}

async fn not_found(uri: Uri) -> impl IntoResponse {
    ApiError::NotFound(uri.path().to_owned())
}

async fn not_allowed(method: Method, uri: Uri) -> impl IntoResponse {
    ApiError::NotAllowed(format!("{method} {}", uri.path()))
}

/// Serves [`router`] on `listener` until `shutdown` completes, then
/// finishes the requests under way.
pub async fn serve(
    listener: tokio::net::TcpListener,
    shutdown: impl Future<Output = ()> + Send + 'static,
) -> std::io::Result<()> {
    axum::serve(listener, router())
        .with_graceful_shutdown(shutdown)
        .await
}

/// Binds `addr`, calls `ready` with the address bound (the port chosen when
/// `addr`'s is 0), and serves until Ctrl-C (SIGINT) on a runtime of its own.
pub fn run(addr: SocketAddr, ready: impl FnOnce(SocketAddr)) -> std::io::Result<()> {
    let runtime = tokio::runtime::Builder::new_multi_thread().enable_all().build()?;
    runtime.block_on(async move {
        let listener = tokio::net::TcpListener::bind(addr).await?;
        ready(listener.local_addr()?);
        serve(listener, async {
            // Without a signal handler there is nothing to wait for but the process's end.
            if tokio::signal::ctrl_c().await.is_err() {
                std::future::pending::<()>().await;
            }
        })
        .await
    })
}
