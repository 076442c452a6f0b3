//! Writes the physical loop's system description (JSON) to the path given: what
//! `cargo xtask dist` turns into dist/rtac_loop.ssp.

fn main() {
    let Some(path) = std::env::args().nth(1) else {
        eprintln!("usage: describe-rtac-loop <out.json>");
        std::process::exit(2);
    };
    let sys = tora_cosim::rtac_system();
    if let Err(e) = sys
        .validate()
        .and_then(|()| sys.to_json())
        .and_then(|j| std::fs::write(&path, j).map_err(|e| format!("{path}: {e}")))
    {
        eprintln!("describe-rtac-loop: {e}");
        std::process::exit(1);
    }
}
