//! `whipple diff` end to end: exit codes 0 (agrees), 1 (differs), 2 (bad
//! file), the `--all` JSON contract, and errors with file, line and column.

use std::path::PathBuf;
use std::process::Command;

fn whipple(args: &[&str]) -> std::process::Output {
    Command::new(env!("CARGO_BIN_EXE_whipple"))
        .args(args)
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .output()
        .expect("the binary runs")
}

fn published(name: &str) -> String {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("../published")
        .join(name)
        .display()
        .to_string()
}

#[test]
fn exit_code_says_agrees_or_differs() {
    let out = whipple(&["diff", &published("meijaard-2007.toml")]);
    assert_eq!(
        out.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    assert!(String::from_utf8_lossy(&out.stdout).contains("verdict: agrees"));
    let out = whipple(&["diff", &published("neimark-fufaev-1967.toml")]);
    assert_eq!(out.status.code(), Some(1));
    let text = String::from_utf8_lossy(&out.stdout);
    assert!(text.contains("verdict: differs (a4, b2, b3, b4)"), "{text}");
    assert!(text.contains("[c1*g*l/c]"), "{text}");
}

#[test]
fn json_of_one_file_has_every_item() {
    let out = whipple(&["diff", &published("bower-1915.toml"), "--format", "json"]);
    assert_eq!(out.status.code(), Some(1));
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).expect("valid JSON");
    assert_eq!(v["verdict"], "differs");
    assert_eq!(v["source"], "reconstructed");
    let items: Vec<&serde_json::Value> = v["sections"]
        .as_array()
        .unwrap()
        .iter()
        .flat_map(|s| s["items"].as_array().unwrap())
        .collect();
    let k = items.iter().find(|i| i["name"] == "K_phi").unwrap();
    assert_eq!(k["terms"][0]["kind"], "missing");
    assert_eq!(k["terms"][0]["term"], "-g*nu");
}

#[test]
fn all_lists_every_shipped_model_in_the_contract() {
    let out = whipple(&["diff", "--all", "--format", "json"]);
    assert_eq!(
        out.status.code(),
        Some(1),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let text = String::from_utf8_lossy(&out.stdout);
    let v: serde_json::Value = serde_json::from_str(&text).expect("valid JSON");
    let list = v.as_array().unwrap();
    assert_eq!(list.len(), 18);
    for o in list {
        let keys: Vec<&str> = o.as_object().unwrap().keys().map(String::as_str).collect();
        let mut sorted = keys.clone();
        sorted.sort();
        assert_eq!(sorted, ["differing", "file", "read_from", "source", "verdict"]);
        assert!(["agrees", "differs", "reported"].contains(&o["verdict"].as_str().unwrap()));
        assert!(!o["read_from"].as_str().unwrap().is_empty());
        assert!(o["source"] == "original" || o["source"] == "reconstructed");
        assert_eq!(
            o["verdict"] == "agrees",
            o["differing"].as_array().unwrap().is_empty()
        );
    }
    // The fields come in the order.
    let first = text.find("\"file\"").unwrap();
    let order: Vec<usize> = [
        "\"file\"",
        "\"verdict\"",
        "\"differing\"",
        "\"source\"",
        "\"read_from\"",
    ]
    .iter()
    .map(|k| text[first..].find(k).unwrap())
    .collect();
    assert!(order.windows(2).all(|w| w[0] < w[1]), "{order:?}");
    let verdict = |file: &str| list.iter().find(|o| o["file"] == file).unwrap()["verdict"].clone();
    for agrees in [
        "meijaard-2007.toml",
        "carvallo-1901.toml",
        "sommerfeld-klein-1903.toml",
        "timoshenko-young-1948.toml",
        "dohring-1955.toml",
        "weir-1972.toml",
        "moore-2025-bicycleparameters.toml",
        "wadman-2020-autonomous-bike.toml",
    ] {
        assert_eq!(verdict(agrees), "agrees", "{agrees}");
    }
    assert_eq!(verdict("gobas-1978.toml"), "reported");
    assert_eq!(verdict("peterson-2013-whipple-eig-js.toml"), "differs");
    let text = whipple(&["diff", "--all"]);
    let lines = String::from_utf8_lossy(&text.stdout).lines().count();
    assert_eq!(lines, 18);
}

#[test]
fn bad_files_exit_2_with_a_position() {
    let dir = std::env::temp_dir().join(format!("whipple-cli-diff-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let text = std::fs::read_to_string(published("neimark-fufaev-1967.toml")).unwrap();
    let bad = dir.join("bad.toml");
    std::fs::write(&bad, text.replace("a5 = \"-g*m_t*h_t\"", "a5 = \"-g*m_t*hh\"")).unwrap();
    let path = bad.display().to_string();
    let out = whipple(&["diff", &path]);
    assert_eq!(out.status.code(), Some(2));
    let err = String::from_utf8_lossy(&out.stderr);
    let line = text.lines().position(|l| l.contains("a5 = ")).unwrap() + 1;
    assert!(
        err.contains(&format!("{path}:{line}:14: unknown symbol \"hh\"")),
        "{err}"
    );
    let out = whipple(&["diff", "no-such-file.toml"]);
    assert_eq!(out.status.code(), Some(2));
    // --all with a bad file among good ones exits 2 and names it.
    std::fs::copy(published("carvallo-1901.toml"), dir.join("carvallo-1901.toml")).unwrap();
    let out = whipple(&["diff", "--all", "--dir", &dir.display().to_string()]);
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stdout).contains("carvallo-1901.toml  agrees"));
    assert!(String::from_utf8_lossy(&out.stderr).contains("bad.toml:"));
    // A file cut short between tables is valid TOML that compares nothing.
    let cut = dir.join("cut.toml");
    let end = text.find("[[equation]]").unwrap();
    std::fs::write(&cut, &text[..end]).unwrap();
    let out = whipple(&["diff", &cut.display().to_string()]);
    assert_eq!(out.status.code(), Some(2));
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        err.contains("nothing to compare: the file has no [[equation]]"),
        "{err}"
    );
    // A table with absurdly many entries is refused before anything is compared.
    let many: String = (0..2001).map(|k| format!("d{k} = \"w\"\n")).collect();
    let long = dir.join("long.toml");
    let with = text.replacen(
        "[coefficients]\n",
        &format!("[definitions]\n{many}\n[coefficients]\n"),
        1,
    );
    assert_ne!(with, text);
    std::fs::write(&long, with).unwrap();
    let out = whipple(&["diff", &long.display().to_string()]);
    assert_eq!(out.status.code(), Some(2));
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(err.contains("[definitions] has 2"), "{err}");
    assert!(
        err.contains("entries: a model file has at most 2000 per table"),
        "{err}"
    );
    // An expression whose expansion could not finish is refused, by position.
    let meijaard = std::fs::read_to_string(published("meijaard-2007.toml")).unwrap();
    let huge = dir.join("huge.toml");
    let identity = "((mR + mB)/(mH + mF) + (mH + mF)/(mR + mB))^12";
    std::fs::write(
        &huge,
        meijaard.replace(
            "K0_dd = \"-S_A*sin(lam)\"",
            &format!("K0_dd = \"-S_A*sin(lam)*{identity}\""),
        ),
    )
    .unwrap();
    let out = whipple(&["diff", &huge.display().to_string()]);
    assert_eq!(out.status.code(), Some(2));
    let err = String::from_utf8_lossy(&out.stderr);
    let line = meijaard.lines().position(|l| l.starts_with("K0_dd = ")).unwrap() + 1;
    assert!(
        err.contains(&format!("huge.toml:{line}:9: K0_dd: too large to compare")),
        "{err}"
    );
    // Definitions that each use the two before them are bounded once each
    // (bounding them afresh at every use took exponential time).
    // (Each a product, so the degrees grow as Fibonacci numbers: a sum
    // would be a multiple of c, one term however long the chain.)
    let mut chain = String::from("[definitions]\nd0 = \"c\"\nd1 = \"c\"\n");
    for k in 2..40 {
        chain += &format!("d{k} = \"d{}*d{}/c + c\"\n", k - 1, k - 2);
    }
    let fib = dir.join("fib.toml");
    let with = text
        .replacen("[coefficients]\n", &format!("{chain}\n[coefficients]\n"), 1)
        .replacen("a1 = \"T_yy\"", "a1 = \"T_yy*d39/c\"", 1);
    assert!(with.contains("d39/c"));
    std::fs::write(&fib, with).unwrap();
    let out = whipple(&["diff", &fib.display().to_string()]);
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("too large to compare"));
    // --all over a folder without models is an error, not silence.
    let empty = dir.join("empty");
    std::fs::create_dir_all(&empty).unwrap();
    let out = whipple(&["diff", "--all", "--dir", &empty.display().to_string()]);
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("has no .toml files to compare"));
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn an_endless_or_huge_file_is_refused_after_reading_past_the_cap() {
    let out = whipple(&["diff", "/dev/zero"]);
    assert_eq!(out.status.code(), Some(2));
    assert_eq!(
        String::from_utf8_lossy(&out.stderr),
        "whipple: cannot read /dev/zero: larger than 1024 KiB (a published model is a few KiB)\n"
    );
    let path = std::env::temp_dir().join(format!("whipple-diff-huge-{}.toml", std::process::id()));
    std::fs::write(&path, format!("# {}\n", "x".repeat(1 << 20))).unwrap();
    let out = whipple(&["diff", path.to_str().unwrap()]);
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("larger than 1024 KiB"));
    std::fs::remove_file(&path).unwrap();
}

/// Runs `whipple diff file` under a 2 GB address-space limit and a 20 s
/// timeout (by the shell's `ulimit` and coreutils' `timeout`).
fn diff_bounded(file: &std::path::Path) -> std::process::Output {
    let script = format!(
        "ulimit -v 2000000; exec timeout 20 {} diff {}",
        env!("CARGO_BIN_EXE_whipple"),
        file.display()
    );
    Command::new("sh").args(["-c", &script]).output().unwrap()
}

#[test]
fn any_accepted_file_is_compared_in_bounded_memory() {
    let dir = std::env::temp_dir().join(format!("whipple-diff-memory-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let text = std::fs::read_to_string(published("carvallo-1901.toml")).unwrap();
    let line = text.lines().position(|l| l == "L2 = \"0\"").unwrap() + 1;
    let huge = [
        ("power", "(h_r + l_r + c_w)^400".to_owned()),
        (
            "nested",
            format!("{}h_r{}", "(".repeat(100_000), ")".repeat(100_000)),
        ),
        (
            "product",
            (1..65_000)
                .map(|k| format!("(h_r+{k}*l_r)"))
                .collect::<Vec<_>>()
                .join("*"),
        ),
    ];
    for (name, expr) in huge {
        let file = dir.join(format!("{name}.toml"));
        std::fs::write(&file, text.replace("L2 = \"0\"", &format!("L2 = \"{expr}\""))).unwrap();
        assert!(std::fs::metadata(&file).unwrap().len() < 1 << 20);
        let out = diff_bounded(&file);
        let err = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(2), "{name}: {err}");
        assert_eq!(err.lines().count(), 1, "{name}: {err}");
        let at = format!("{name}.toml:{line}:");
        assert!(err.contains(&at), "{name}: {err}");
        assert!(
            err.contains("too large to compare") || err.contains("nesting at most"),
            "{name}: {err}"
        );
    }
    // A power that is large but realistic is compared (and differs: L2 is 0).
    let file = dir.join("moderate.toml");
    std::fs::write(
        &file,
        text.replace("L2 = \"0\"", "L2 = \"m_r*V*(h_r + l_r + c_w)^20/c_w^19\""),
    )
    .unwrap();
    let out = diff_bounded(&file);
    assert_eq!(
        out.status.code(),
        Some(1),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let _ = std::fs::remove_dir_all(&dir);
}
