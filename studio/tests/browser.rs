//! The studio's page in a real headless Chromium (chromedriver, WebDriver):
//! a preset's weave speed, an edit that changes the stable range, a bad
//! value marked while the plot stays, the map tab and a click on a cell, an
//! uploaded file, the modes tab against the Rust API's modes, the response
//! tab's Bode plot and right-half-plane zeros, the lean-feedback gain
//! moving the stable range, the keyboard, no request off 127.0.0.1, and no sideways
//! scrolling at 1280 and 390 px (screenshots in `target/studio-screenshots/`).
//! It prints the measured times: an edit to the redrawn plot (1000 speeds),
//! an edit to the redrawn modes, and a 200 x 200 map from the click to the
//! picture.
//!
//! The expected speeds are BicycleParameters 1.5.2's (see `tests/api.rs`).
//! Without Chromium the test says so and passes, unless
//! `WHIPPLE_REQUIRE_CHROMIUM=1`.

use serde_json::{json, Value};
use std::path::Path;
use std::time::Duration;
use whipple_browser::fantoccini::key::Key;
use whipple_browser::fantoccini::Locator;
use whipple_browser::Browser;

const WAIT: Duration = Duration::from_secs(30);

/// Elements wider than the viewport or left of it, and whether the page scrolls sideways.
const OVERFLOW: &str = r#"
const vw = document.documentElement.clientWidth, out = [];
if (document.documentElement.scrollWidth > vw) out.push('page scrolls sideways: ' + document.documentElement.scrollWidth + ' > ' + vw);
for (const el of document.body.querySelectorAll('*')) {
  const r = el.getBoundingClientRect();
  if (r.width === 0 && r.height === 0) continue;
  if (r.right > vw + 0.5 || r.left < -0.5) out.push(el.localName + '#' + el.id + '.' + (el.getAttribute('class') ?? '') + ' [' + Math.round(r.left) + ', ' + Math.round(r.right) + ']');
}
return out.slice(0, 20);
"#;

/// An element's text, shown or not (WebDriver's text is only what is shown).
async fn text(b: &Browser, id: &str) -> String {
    let v = b
        .eval(
            "return document.getElementById(arguments[0]).textContent",
            vec![json!(id)],
        )
        .await;
    v.as_str().unwrap_or_else(|| panic!("no element {id}")).to_owned()
}

async fn redraws(b: &Browser) -> u64 {
    b.eval("return window.studio.redraws", vec![])
        .await
        .as_u64()
        .unwrap()
}

/// Sets a field the way typing does (value, then an input event) and
/// returns the page's own time from the edit to the redrawn plot, ms.
async fn edit(b: &Browser, field: &str, value: &str) -> f64 {
    let before = redraws(b).await;
    let script = "const i = document.getElementById('field-' + arguments[0]); i.value = arguments[1]; i.dispatchEvent(new Event('input'));";
    b.eval(script, vec![json!(field), json!(value)]).await;
    let wait = format!("return window.studio.redraws > {before} && window.studio.lastRedrawMs");
    b.until(&wait, WAIT).await.as_f64().unwrap()
}

fn median(mut v: Vec<f64>) -> f64 {
    v.sort_by(f64::total_cmp);
    v[v.len() / 2]
}

async fn design_tab(b: &Browser) {
    let before = redraws(b).await;
    assert!(
        text(b, "weave-speed").await.starts_with("4.2924"),
        "benchmark weave: {}",
        text(b, "weave-speed").await
    );
    assert!(text(b, "capsize-speed").await.starts_with("6.0243"));
    let stable = text(b, "stable-range").await;
    assert_eq!(stable, "4.2924 to 6.0243 m/s");
    // A typed edit: the trail halved moves the stable range.
    let c = b.client.find(Locator::Id("field-c")).await.unwrap();
    c.clear().await.unwrap();
    c.send_keys("0.04").await.unwrap();
    b.until(&format!("return window.studio.settled && window.studio.redraws > {before} && document.getElementById('field-c').value === '0.04'"), WAIT).await;
    let changed = text(b, "stable-range").await;
    assert_ne!(changed, stable);
    // A bad value: marked with a reason, the plot and the numbers stay.
    let plot = b
        .eval("return document.getElementById('plot').toDataURL()", vec![])
        .await;
    c.send_keys("x").await.unwrap();
    let reason = b
        .until(
            "return document.querySelector('.field.bad[data-field=\"c\"] .reason')?.textContent",
            WAIT,
        )
        .await;
    assert!(reason.as_str().unwrap().contains("c:"), "{reason}");
    // A value the server refuses (a negative mass): the reason names it.
    let m = b.client.find(Locator::Id("field-mB")).await.unwrap();
    m.clear().await.unwrap();
    m.send_keys("-85").await.unwrap();
    let reason = b
        .until(
            "return document.querySelector('.field.bad[data-field=\"mB\"] .reason')?.textContent",
            WAIT,
        )
        .await;
    assert!(reason.as_str().unwrap().contains("mB"), "{reason}");
    assert_eq!(
        b.eval("return document.getElementById('plot').toDataURL()", vec![])
            .await,
        plot,
        "the last good plot stays"
    );
    assert_eq!(text(b, "stable-range").await, changed);
    // The redraw after an edit, 1000 speeds, timed in the page.
    let mut times = Vec::new();
    edit(b, "mB", "85").await;
    for k in 0..20 {
        times.push(edit(b, "c", if k % 2 == 0 { "0.07" } else { "0.08" }).await);
    }
    eprintln!(
        "studio: edit to redrawn plot (1000 speeds): median {:.1} ms, max {:.1} ms over {} edits",
        median(times.clone()),
        times.iter().copied().fold(0.0, f64::max),
        times.len()
    );
}

async fn click(b: &Browser, id: &str) {
    b.client
        .find(Locator::Id(id))
        .await
        .unwrap()
        .click()
        .await
        .unwrap();
}

async fn counter(b: &Browser, name: &str) -> u64 {
    b.eval(&format!("return window.studio.{name}"), vec![])
        .await
        .as_u64()
        .unwrap()
}

/// The numbers in a text, in order (`-0.7753 + 4.4649i` gives both parts).
fn numbers(text: &str) -> Vec<f64> {
    let signed = text.replace('−', "-").replace("+ ", "+").replace("- ", "-");
    signed
        .split(|c: char| !(c.is_ascii_digit() || c == '.' || c == '-' || c == '+'))
        .filter_map(|w| w.parse().ok())
        .collect()
}

/// The modes table shows what `whipple modes --preset PRESET --speed SPEED`
/// computes (through the Rust API): each mode's eigenvalue and frequency,
/// and two phasor arrows a mode.
async fn modes_table(b: &Browser, preset: &str, speed: f64, unit: &str) {
    let m = whipple_report::motion::Motion::new(whipple_report::Source::preset(preset).unwrap());
    let want = m.modes("--speed", &[speed]).unwrap();
    for mode in &want[0].modes {
        let name = mode.name.name();
        let row: Value = b.eval("return [...document.querySelectorAll('#modes-table tr')].filter(r => r.dataset.mode === arguments[0]).map(r => [...r.cells].map(c => c.textContent))", vec![json!(name)]).await;
        let cells = row[0]
            .as_array()
            .unwrap_or_else(|| panic!("no row for {name}: {row}"));
        let z = numbers(cells[1].as_str().unwrap());
        let (re, im) = (mode.eigenvalue.re, mode.eigenvalue.im);
        let im_shown = row.as_array().unwrap().iter().any(|r| {
            let z = numbers(r[1].as_str().unwrap());
            (z[1] - im).abs() < 6e-5
        });
        assert!(
            (z[0] - re).abs() < 6e-5 && im_shown,
            "{name}: page {cells:?}, CLI {re} {im}"
        );
        let f = numbers(cells[2].as_str().unwrap())[0];
        assert!((f - mode.frequency_hz).abs() < 6e-5, "{name} frequency {f}");
    }
    let status = text(b, "modes-status").await;
    assert!(status.contains(&format!("at {speed} {unit}")), "{status}");
    let phasors = b
        .eval(
            "return document.querySelectorAll('#modes-table svg line').length",
            vec![],
        )
        .await;
    assert_eq!(
        phasors,
        json!(2 * want[0].modes.len()),
        "a lean and a steer arrow a mode"
    );
}

/// The modes tab at the benchmark's 5 m/s against `whipple modes --speed 5`
/// through the Rust API, then the time from an edited field to the
/// redrawn modes (table and named eigenvalues over 201 speeds).
async fn modes_tab(b: &Browser) {
    let before = counter(b, "modesRedraws").await;
    click(b, "tab-modes").await;
    b.until(&format!("return window.studio.modesRedraws > {before}"), WAIT)
        .await;
    modes_table(b, "benchmark", 5.0, "m/s").await;
    // An edit beside the modes tab redraws it, timed in the page.
    let mut times = Vec::new();
    for k in 0..20 {
        let before = counter(b, "modesRedraws").await;
        let script = "const i = document.getElementById('field-c'); i.value = arguments[0]; i.dispatchEvent(new Event('input'));";
        b.eval(script, vec![json!(if k % 2 == 0 { "0.07" } else { "0.08" })])
            .await;
        let wait = format!("return window.studio.modesRedraws > {before} && window.studio.lastModesMs");
        times.push(b.until(&wait, WAIT).await.as_f64().unwrap());
    }
    eprintln!(
        "studio: edit to redrawn modes (table, 201 named speeds): median {:.1} ms, max {:.1} ms over {} edits",
        median(times.clone()),
        times.iter().copied().fold(0.0, f64::max),
        times.len()
    );
    // A bad speed is marked; the table stays.
    let table = text(b, "modes-table").await;
    let speed = b.client.find(Locator::Id("modes-speed")).await.unwrap();
    speed.clear().await.unwrap();
    speed.send_keys("fast").await.unwrap();
    let reason = b.until("return document.querySelector('.control.bad[data-control=\"modes-speed\"] .reason')?.textContent", WAIT).await;
    assert!(reason.as_str().unwrap().starts_with("speed:"), "{reason}");
    assert_eq!(text(b, "modes-table").await, table);
    speed.clear().await.unwrap();
    speed.send_keys("5").await.unwrap();
    b.until("return !document.querySelector('.control.bad')", WAIT)
        .await;
}

/// The response tab: the Bode plot drawn, the right-half-plane zero of
/// steer torque to steer flagged exactly when `whipple response` says so.
async fn response_tab(b: &Browser) {
    let before = counter(b, "responses").await;
    click(b, "tab-response").await;
    b.until(
        &format!("return window.studio.responses > {before} && window.studio.simulations > 0"),
        WAIT,
    )
    .await;
    let blank = b.eval("const c = document.createElement('canvas'); const p = document.getElementById('bode-magnitude'); c.width = p.width; c.height = p.height; return c.toDataURL() === p.toDataURL()", vec![]).await;
    assert_eq!(blank, json!(false), "the Bode plot is drawn");
    let m = whipple_report::motion::Motion::new(whipple_report::Source::preset("benchmark").unwrap());
    let freqs = whipple_dynamics::spec::frequencies(whipple_dynamics::spec::DEFAULT_FREQUENCIES).unwrap();
    for output in ["lean", "steer"] {
        let before = counter(b, "responses").await;
        b.eval("const s = document.getElementById('response-output'); s.value = arguments[0]; s.dispatchEvent(new Event('change'));", vec![json!(output)]).await;
        b.until(&format!("return window.studio.responses > {before}"), WAIT)
            .await;
        let o = whipple_dynamics::spec::output(output).unwrap();
        let r = m
            .response(5.0, whipple_dynamics::response::Input::SteerTorque, o, &freqs)
            .unwrap();
        let flagged = b
            .eval(
                "return document.querySelectorAll('#response-roots .rhp').length",
                vec![],
            )
            .await;
        assert_eq!(
            flagged,
            json!(r.transfer.right_half_plane_zeros().len()),
            "{output}"
        );
        let roots = text(b, "response-roots").await;
        let weave = format!("{:.4} Hz", r.weave_hz.unwrap());
        assert!(roots.contains(&weave), "{roots} lacks {weave}");
    }
}

/// The lean-feedback gain k_chi, edited in the form, moves the stable range.
async fn lean_feedback(b: &Browser) {
    click(b, "tab-design").await;
    // Back on the design tab, its plots are redrawn first.
    b.until("return window.studio.settled", WAIT).await;
    let stable = text(b, "stable-range").await;
    edit(b, "k_chi", "2").await;
    let changed = text(b, "stable-range").await;
    assert_ne!(changed, stable, "k_chi = 2 N m/rad");
    edit(b, "k_chi", "").await;
    assert_eq!(text(b, "stable-range").await, stable);
}

async fn map_tab(b: &Browser) {
    b.client
        .find(Locator::Id("tab-map"))
        .await
        .unwrap()
        .click()
        .await
        .unwrap();
    let mut times = Vec::new();
    for _ in 0..3 {
        let before = b
            .eval("return window.studio.maps", vec![])
            .await
            .as_u64()
            .unwrap();
        b.client
            .find(Locator::Id("map-go"))
            .await
            .unwrap()
            .click()
            .await
            .unwrap();
        let ms = b
            .until(
                &format!("return window.studio.maps > {before} && window.studio.lastMapMs"),
                WAIT,
            )
            .await;
        times.push(ms.as_f64().unwrap());
    }
    let status = text(b, "map-status").await;
    assert!(status.starts_with("200 × 200 designs"), "{status}");
    eprintln!(
        "studio: 200 x 200 map, click to picture: median {:.0} ms over {} maps",
        median(times.clone()),
        times.len()
    );
    let before = redraws(b).await;
    let weave = text(b, "weave-speed").await;
    b.client
        .find(Locator::Id("map"))
        .await
        .unwrap()
        .click()
        .await
        .unwrap();
    b.until(&format!("return window.studio.redraws > {before}"), WAIT)
        .await;
    let status = text(b, "map-status").await;
    assert!(status.starts_with("loaded c = "), "{status}");
    // The middle cell: the design's trail and tilt are the map's middle values.
    let loaded: Value = b.eval("return [Number(document.getElementById('field-c').value), Number(document.getElementById('field-lam').value)]", vec![]).await;
    let c = loaded[0].as_f64().unwrap();
    assert!((c - 0.08).abs() < 0.01 && c != 0.08, "c = {c}");
    assert_ne!(text(b, "weave-speed").await, weave);
    // The keyboard: arrow keys move the cursor, Enter loads.
    let before = redraws(b).await;
    let canvas = b.client.find(Locator::Id("map")).await.unwrap();
    canvas
        .send_keys(&format!(
            "{}{}{}",
            char::from(Key::Right),
            char::from(Key::Right),
            char::from(Key::Enter)
        ))
        .await
        .unwrap();
    b.until(&format!("return window.studio.redraws > {before}"), WAIT)
        .await;
    let c2 = b
        .eval("return Number(document.getElementById('field-c').value)", vec![])
        .await
        .as_f64()
        .unwrap();
    assert!(c2 > c, "two cells right of {c}: {c2}");
}

async fn upload(b: &Browser, dir: &Path) {
    b.client
        .find(Locator::Id("tab-design"))
        .await
        .unwrap()
        .click()
        .await
        .unwrap();
    let file = dir.join("Pista.txt");
    std::fs::write(
        &file,
        include_str!("../../model/tests/data/bicycleparameters/PistaBenchmark.txt"),
    )
    .unwrap();
    let before = redraws(b).await;
    let input = b.client.find(Locator::Id("upload")).await.unwrap();
    input
        .send_keys(&file.canonicalize().unwrap().display().to_string())
        .await
        .unwrap();
    b.until(&format!("return window.studio.redraws > {before} && document.getElementById('design-status').textContent.includes('Pista.txt')"), WAIT).await;
    assert!(
        text(b, "weave-speed").await.starts_with("3.6743"),
        "Pista: {}",
        text(b, "weave-speed").await
    );
    // The address holds the design: a reload reproduces it.
    b.client.refresh().await.unwrap();
    b.until("return window.studio && window.studio.redraws > 0", WAIT)
        .await;
    assert!(text(b, "weave-speed").await.starts_with("3.6743"));
}

async fn keyboard_and_compare(b: &Browser) {
    let tab = b.client.find(Locator::Id("tab-design")).await.unwrap();
    tab.send_keys(&char::from(Key::Right).to_string()).await.unwrap();
    b.until("return document.getElementById('tab-modes').getAttribute('aria-selected') === 'true' && document.activeElement.id === 'tab-modes'", WAIT).await;
    b.client
        .find(Locator::Id("tab-compare"))
        .await
        .unwrap()
        .click()
        .await
        .unwrap();
    b.eval("document.getElementById('compare-2').value = 'Yellowrev'", vec![])
        .await;
    b.client
        .find(Locator::Id("compare-go"))
        .await
        .unwrap()
        .click()
        .await
        .unwrap();
    let rows = b
        .until(
            "const n = document.querySelectorAll('#compare-table tr').length; return n > 1 && n",
            WAIT,
        )
        .await;
    assert_eq!(rows, json!(4), "a header and three bicycles");
    assert!(
        text(b, "compare-table").await.contains("3.7592"),
        "Yellowrev's weave"
    );
}

/// A link to a tab of a preset in the thesis's units: its modes in mph.
async fn thesis_units_on_the_modes_tab(b: &Browser, addr: std::net::SocketAddr) {
    b.client
        .goto(&format!("http://{addr}/?preset=schwinn-varsity&tab=modes"))
        .await
        .unwrap();
    b.until("return window.studio && window.studio.modesRedraws > 0", WAIT)
        .await;
    let selected = b
        .eval(
            "return document.getElementById('tab-modes').getAttribute('aria-selected')",
            vec![],
        )
        .await;
    assert_eq!(selected, json!("true"));
    modes_table(b, "schwinn-varsity", 12.0, "mph").await;
}

async fn layout(b: &Browser, dir: &Path) {
    for width in [1280u32, 390] {
        b.viewport(width, 900).await;
        let laid_out = b
            .eval("return document.documentElement.clientWidth", vec![])
            .await;
        assert_eq!(laid_out, json!(width), "the page is laid out at {width} px");
        for tab in ["design", "modes", "response", "map", "compare"] {
            b.client
                .find(Locator::Id(&format!("tab-{tab}")))
                .await
                .unwrap()
                .click()
                .await
                .unwrap();
            let go = match tab {
                "modes" => Some(("tab-modes", "window.studio.modesRedraws")),
                "response" => Some(("tab-response", "window.studio.responses")),
                "map" => Some(("map-go", "window.studio.maps")),
                "compare" => Some(("compare-go", "window.studio.compares")),
                _ => None,
            };
            if let Some((button, counter)) = go {
                let before = b.eval(&format!("return {counter}"), vec![]).await;
                b.client
                    .find(Locator::Id(button))
                    .await
                    .unwrap()
                    .click()
                    .await
                    .unwrap();
                b.until(&format!("return {counter} !== {before}"), WAIT).await;
            }
            tokio::time::sleep(Duration::from_millis(150)).await;
            let overflow = b.eval(OVERFLOW, vec![]).await;
            assert_eq!(overflow, json!([]), "{width} px, {tab} tab");
            b.screenshot(&dir.join(format!("{tab}-{width}.png"))).await;
        }
    }
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn the_studio_works_in_chromium() {
    let Some(b) = Browser::launch("the studio's page").await else {
        return;
    };
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("../target/studio-screenshots");
    std::fs::create_dir_all(&dir).unwrap();
    let listener = tokio::net::TcpListener::bind("127.0.0.1:0").await.unwrap();
    let addr = listener.local_addr().unwrap();
    let (stop, stopped) = tokio::sync::oneshot::channel::<()>();
    let server = tokio::spawn(whipple_studio::serve(listener, async {
        let _ = stopped.await;
    }));
    b.client
        .goto(&format!("http://{addr}/?preset=benchmark"))
        .await
        .unwrap();
    b.until("return window.studio && window.studio.redraws > 0", WAIT)
        .await;
    modes_tab(&b).await;
    response_tab(&b).await;
    lean_feedback(&b).await;
    design_tab(&b).await;
    map_tab(&b).await;
    upload(&b, &dir).await;
    keyboard_and_compare(&b).await;
    thesis_units_on_the_modes_tab(&b, addr).await;
    layout(&b, &dir).await;
    let foreign = b.eval("return performance.getEntries().map(e => e.name).filter(n => /^[a-z]+:/.test(n) && !n.startsWith(location.origin + '/') && !n.startsWith('blob:' + location.origin))", vec![]).await;
    assert_eq!(foreign, json!([]), "requests off 127.0.0.1");
    b.close().await;
    stop.send(()).unwrap();
    server.await.unwrap().unwrap();
    eprintln!("studio screenshots in {}", dir.display());
}
