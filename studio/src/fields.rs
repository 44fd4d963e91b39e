//! What the page shows beside each parameter: what it is, its unit in each
//! unit system and a plausible range for a bicycle with a rider (a hint,
//! not a rule: the model's own checks and warnings decide), all from
//! [`whipple_model::describe`].

use serde_json::{json, Value};
use whipple_model::describe::describe;
use whipple_model::params::Form;
use whipple_model::units::Units;

/// Every form's fields, required then optional, each with its description,
/// units and plausible ranges: `{"benchmark": [{"name", ...}], ...}`.
pub fn fields() -> Value {
    let form_fields = |form: Form| -> Vec<Value> {
        let required = form.required().iter().map(|n| (n, true));
        let optional = form
            .optional()
            .iter()
            .filter(|n| !matches!(**n, "IRzz" | "IFzz"))
            .map(|n| (n, false));
        required
            .chain(optional)
            .filter_map(|(name, req)| {
                let d = describe(name)?;
                let (k, si, thesis) = (d.kind, Units::Si, Units::Thesis);
                Some(json!({
                    "name": name, "required": req, "describe": d.what,
                    "unit": { "si": k.unit(si), "thesis": k.unit(thesis) },
                    "plausible": { "si": k.plausible(si), "thesis": k.plausible(thesis) },
                }))
            })
            .collect()
    };
    json!({
        "appendix-b": form_fields(Form::AppendixB),
        "tensor": form_fields(Form::Tensor),
        "benchmark": form_fields(Form::Benchmark),
    })
}
