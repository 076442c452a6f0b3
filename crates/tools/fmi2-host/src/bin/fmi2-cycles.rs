//! Instantiate / initialize / step / get, set, serialize and free FMU states / free an
//! FMU many times, for leak checks under
//! valgrind or LeakSanitizer.
//!
//! usage: fmi2-cycles <file.fmu> <cycles> [steps per cycle] [step size]

use fmi2_host::{Fmu, Kind, OK};

fn main() {
    if let Err(e) = run() {
        eprintln!("fmi2-cycles: {e}");
        std::process::exit(1);
    }
}

fn null() -> fmi_sys::fmi2::fmi2FMUstate {
    std::ptr::null_mut()
}

fn state_ok(k: usize, s: u32) -> Result<(), String> {
    if s == OK {
        Ok(())
    } else {
        Err(format!("cycle {k}: an FMU-state call returned {s}"))
    }
}

fn run() -> Result<(), String> {
    let a: Vec<String> = std::env::args().collect();
    let (Some(fmu), Some(cycles)) = (a.get(1), a.get(2).and_then(|s| s.parse::<usize>().ok()))
    else {
        return Err("usage: fmi2-cycles <file.fmu> <cycles> [steps] [h]".into());
    };
    let steps: usize = a.get(3).and_then(|s| s.parse().ok()).unwrap_or(10);
    let h: f64 = a.get(4).and_then(|s| s.parse().ok()).unwrap_or(0.01);
    let dir = std::env::temp_dir().join(format!("fmi2-cycles-{}", std::process::id()));
    let fmu = Fmu::unpack(std::path::Path::new(fmu), &dir)?;
    for k in 0..cycles {
        let kind = if k % 2 == 0 {
            Kind::CoSimulation
        } else {
            Kind::ModelExchange
        };
        let i = fmu
            .instantiate("cycle", kind, k % 3 == 0)
            .map_err(|e| e.0)?;
        if i.init(None, None) != OK {
            return Err(format!(
                "cycle {k}: initialization failed: {:?}",
                i.log.take()
            ));
        }
        if kind == Kind::CoSimulation {
            let mut t = 0.0;
            for _ in 0..steps {
                if i.do_step(t, h) != OK {
                    return Err(format!("cycle {k}: fmi2DoStep failed: {:?}", i.log.take()));
                }
                t += h;
            }
            // FMU state: two held at once, one serialized and restored into a third, a
            // rollback, freed in another order than taken.
            let (mut s1, mut s2, mut s3) = (null(), null(), null());
            state_ok(k, i.get_state(&mut s1))?;
            let _ = i.do_step(t, h);
            state_ok(k, i.get_state(&mut s2))?;
            let blob = i
                .serialize_state(s1)
                .map_err(|s| format!("cycle {k}: serialize {s}"))?;
            state_ok(k, i.deserialize_state(&blob, &mut s3))?;
            state_ok(k, i.set_state(s3))?;
            let _ = i.deserialize_state(&blob[..blob.len() / 2], &mut s3); // refused
            state_ok(k, i.free_state(&mut s2))?;
            state_ok(k, i.free_state(&mut s3))?;
            state_ok(k, i.free_state(&mut s1))?;
            // An error path too: a refused call logs and allocates a message.
            let _ = i.do_step(t + 1.0, h);
        }
        let _ = i.terminate();
    }
    let _ = std::fs::remove_dir_all(&dir);
    println!("{cycles} cycles of {steps} steps done");
    Ok(())
}
