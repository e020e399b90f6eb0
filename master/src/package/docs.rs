//! `documentation/index.html` of each model's FMU: the model's own page
//! text around the rows generated from its variable table.

use compressor_suspension::fmi2::models::Entry;
use compressor_suspension::fmi2::table::ValueType;

use crate::MasterError;

fn escape(text: &str) -> String {
    text.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
}

fn variable_rows(model: &Entry) -> String {
    let mut rows = String::new();
    for (vr, v) in (model.variables)().iter().enumerate() {
        let kind = match v.value_type {
            ValueType::Real => "Real".to_string(),
            ValueType::Integer => "Integer".to_string(),
            ValueType::Boolean => "Boolean".to_string(),
            ValueType::Enumeration(e) => format!("{} ({})", e.type_name, e.listing()),
        };
        let start = v.start.map_or(String::new(), |s| format!("{s}"));
        let range = v
            .range
            .map_or(String::new(), |(lo, hi)| format!("{lo} to {hi}"));
        rows += &format!(
            "<tr><td><code>{}</code></td><td>{vr}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td></tr>\n",
            v.name,
            v.causality.as_str(),
            v.variability.as_str(),
            escape(&kind),
            start,
            escape(v.unit),
            range,
            escape(v.description)
        );
    }
    rows
}

/// The page of `model`.
pub fn index_html(model: &Entry) -> Result<String, MasterError> {
    match model.identifier {
        "CompressorSuspension" => Ok(compressor_suspension(model)),
        other => Err(MasterError::Experiment(format!(
            "no documentation page is written for model {other}"
        ))),
    }
}

fn compressor_suspension(model: &Entry) -> String {
    let guid = model.guid;
    format!(
        r#"<!DOCTYPE html>
<html lang="en"><head><meta charset="utf-8"><title>CompressorSuspension FMU</title>
<style>body{{font-family:sans-serif;max-width:70em;margin:2em auto}}table{{border-collapse:collapse}}td,th{{border:1px solid #ccc;padding:2px 6px;font-size:90%}}</style></head>
<body>
<h1>CompressorSuspension: a hermetic compressor on four helical springs</h1>
<p>FMI 2.0 Co-Simulation FMU, GUID <code>{guid}</code>. The compressor block is a 6-DoF rigid body on four
vertical helical springs inside a rigid shell, shaken by the piston's inertia force and the crank's
rotating unbalance at the force point 51 mm above the centre of gravity. Outputs are the accelerations at a
sensor point, the body motion, the load on the shell through the springs and running RMS values.</p>

<h2>Equations</h2>
<p><code>M q'' + C q' + K q = T(r_F)^T F(angle, w, alpha)</code> with <code>q = [X, Y, Z, phi, theta, psi]</code>.</p>
<ul>
<li>Springs at (+a or -b, +-L, -d), each <code>diag(k', k', K)</code>; <code>K = sum T(r_i)^T k_i T(r_i)</code>,
<code>T(r) = [I | -[r]x]</code>.</li>
<li>Design mode: <code>K = G d^4 / (8 D^3 Na)</code>; squared ends, solid length <code>d (Na + 3)</code>; working load m g;
loaded length <code>h_s = L_s + xi m g / K</code>; lateral rate <code>k' = K / (C1 (0.204 (h_s/D)^2 + 0.265))</code>.</li>
<li>Forces: <code>F_x = -m_p x_p'' - m_u e (w^2 cos + alpha sin)</code>, <code>F_y = -m_u e (w^2 sin - alpha cos)</code>,
<code>x_p'' = -r w^2 (cos + lambda cos 2) - r alpha (sin + lambda/2 sin 2)</code>.</li>
<li>Damping: none, mount dampers <code>c = beta k</code>, or Rayleigh <code>alpha M + beta K</code>.</li>
<li>Sensor: <code>a_P = T(r_P) q''</code>; objective (the paper's Eq. 17) <code>sqrt(rms.x^2 + rms.y^2 + rms.z^2)</code>.</li>
</ul>
<h2>Numerics</h2>
<p>The state is advanced with the exact transition matrix <code>exp(A h)</code> of the linear system. At constant
speed the step is exact for any step size (the periodic solution is known in closed form). While the speed
changes (input derivative set with <code>fmi2SetRealInputDerivatives</code>, order 1), the forcing is integrated
with 5-point Gauss-Legendre quadrature on substeps short enough for a relative error below 4e-13 per substep.
The tolerance of <code>fmi2SetupExperiment</code> is not needed and not used. The crank speed input is held over
each step unless its first derivative is set for that step. Running RMS values use the samples at the end of each
step later than <code>rms.startTime</code>.</p>
<h2>Assumptions (defaults: the paper's Table 3 with the assumptions of its reproduction)</h2>
<ul>
<li>Inertias read as kg cm^2 (the paper prints kg mm^2, which is physically impossible).</li>
<li>CG height above the spring tops 57.61 mm (fitted to the first X-theta mode 4.301 Hz).</li>
<li>Crank radius 10 mm, rod 40 mm, reciprocating mass 22.58 g, unbalance 154 g mm, sensor at
(32.36, 32.36, 100) mm: fitted to the paper's Table 6.</li>
<li>Mount dampers with beta = 1.5 ms (the paper has no damping).</li>
<li>Arrangements 1-3 are assumptions; only No. 4 is the paper's.</li>
</ul>
<h2>Using it from FMPy</h2>
<pre>
from fmpy import simulate_fmu
result = simulate_fmu('CompressorSuspension.fmu', stop_time=1.0, output_interval=1e-3,
                      start_values={{'spring.d': 1.8e-3, 'spring.mode': 1, 'spring.material': 4}},
                      output=['sensor.ax', 'sensor.ay', 'sensor.az', 'rms.objective', 'base.Fx'])
print(result['rms.objective'][-1])
</pre>
<h2>Variables</h2>
<table>
<tr><th>name</th><th>vr</th><th>causality</th><th>variability</th><th>type</th><th>start</th><th>unit</th><th>range</th><th>description</th></tr>
{rows}</table>
</body></html>
"#,
        rows = variable_rows(model)
    )
}
