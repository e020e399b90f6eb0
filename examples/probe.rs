use compressor_suspension::model::*;
fn main() {
    let mut p = presets::load("paper").unwrap();
    p.set(Param::ExcitationType, 2.0).unwrap();
    let model = Model::new(&p).unwrap();
    let run = simulate(&model, SpeedProfile::Constant(50.0), StartMode::Rest, 1e-3, 20.0).unwrap();
    let x: Vec<f64> = run.outputs.iter().map(|o| o.cg_acc[0]).collect();
    let s = spectrum::power_spectrum(&x, 1e-3, spectrum::Window::Hann).unwrap();
    for k in 0..300 { if k % 5 == 0 {println!("{:.2} {:e}", s.frequency(k), s.power[k]);} }
    println!("{:?}", &s.peaks(1e-12)[..8]);
    for m in modes(&model) { println!("{} {:.4}", m.label, m.frequency); }
}
