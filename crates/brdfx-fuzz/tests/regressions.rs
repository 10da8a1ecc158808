//! Inputs the fuzz harness once failed on, replayed through the same targets.

use brdfx_fuzz::targets;

/// tobj multiplied a relative normal index past its data (`-9` with one normal) and
/// overflowed: a panic in a debug build, a wrapped index in a release one.
#[test]
fn obj_relative_index_past_the_normals() {
    let text = "v 0 0 0\nv 1 0 0\nv 1 1 0\nvn 0 0 1\nf 1//-9 2//1 3//1\n";
    targets::obj(text.as_bytes()).unwrap();
}
