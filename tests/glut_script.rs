//! Headless GLUT's scripted input and virtual clock, end to end: a C program
//! built against swgl logs every callback with its frame and the clock, run
//! under `SWGL_KEYS`, `SWGL_MOUSE`, `SWGL_FRAMES` and `SWGL_FRAME_MS`; the log
//! must be what the README's rules give (written out by hand below: in a
//! frame, reshape, mouse events, keys, due timers, display, idle; the clock
//! is frame x SWGL_FRAME_MS; a key is pressed then released; `ctrl+c` is 3
//! and `shift+b` is `B`, with glutGetModifiers set in the callback; motion
//! with a button down, passive motion without; the wheel is buttons 3/4;
//! keys come with the last mouse position; a timer set at 120 ms for 50 ms
//! fires in the first frame at or after 170 ms; no entry callback before
//! the script's `enter` (freeglut on X calls it only when the pointer
//! crosses the window); the program exits after the last frame's display,
//! before its idle).
//!
//! Run with `cargo test --release --test glut_script`.

#[path = "support/cprog.rs"]
mod cprog;
use std::process::Command;

#[test]
fn scripted_keys_mouse_and_clock_reach_the_callbacks_in_order() {
    let work = cprog::work_dir("glut-script-test");
    let exe = work.join("prog");
    cprog::build_against_swgl("tests/glut_script/prog.c", &exe);
    let lib = cprog::swgl_lib();
    let out = cprog::run(
        Command::new(&exe)
            .env("LD_LIBRARY_PATH", lib.parent().unwrap())
            .env("SWGL_FRAMES", "6")
            .env("SWGL_FRAME_MS", "40")
            .env("SWGL_OUTPUT", work.join("frame%d.png"))
            .env("SWGL_KEYS", "1:a,2:shift+b 2:<up>;3:ctrl+c,4:+x,5:-x,5:<f1>")
            .env("SWGL_MOUSE", "1:down:left:10,20;2:move:30,40;3:up:left:30,40;4:move:5,6;4:enter;5:wheel:up:7,8;5:leave"),
        "the GLUT program",
    );
    let want = "\
0 reshape 64 48
0 timer 0 t=0
0 display t=0
0 idle
1 mouse 0 down at 10,20
1 key 97 at 10,20 mod 0
1 key up 97 at 10,20
1 display t=40
1 idle
2 motion 30,40
2 key 66 at 30,40 mod 1
2 key up 66 at 30,40
2 special 101 at 30,40 mod 0
2 special up 101 at 30,40
2 display t=80
2 idle
3 mouse 0 up at 30,40
3 key 3 at 30,40 mod 2
3 key up 3 at 30,40
3 timer 1 t=120
3 display t=120
3 idle
4 passive 5,6
4 entry entered
4 key 120 at 5,6 mod 0
4 display t=160
4 idle
5 mouse 3 down at 7,8
5 mouse 3 up at 7,8
5 entry left
5 key up 120 at 7,8
5 special 1 at 7,8 mod 0
5 special up 1 at 7,8
5 timer 2 t=200
5 display t=200
";
    if out != want {
        let diff: Vec<String> = want.lines().zip(out.lines()).enumerate().filter(|(_, (a, b))| a != b).take(5).map(|(i, (a, b))| format!("line {}: want `{a}`, got `{b}`", i + 1)).collect();
        panic!("the callbacks differ from the script's rules:\n{}\n--- got:\n{out}", diff.join("\n"));
    }
    for f in 0..6 {
        assert!(work.join(format!("frame{f}.png")).is_file(), "frame {f} not written");
    }
    assert!(!work.join("frame6.png").exists(), "more than SWGL_FRAMES frames");
}
