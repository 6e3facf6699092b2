"""Bad input through the real CLI entry point: exit code 2, one line on stderr naming the file or option, no
traceback, nothing written (no output, no temporary file). Each case is one that used to give a traceback, run
out of memory, or be accepted silently (issue 8, "Bad input and faults")."""

from __future__ import annotations

import errno
import os

import pytest

from prtkit.cli.main import main

# (argv, words the one-line message must contain); inputs come from the `bad_inputs` fixture (conftest.py)
CASES = [
    # output location
    (["bake", "plane.toml", "-q", "-o", "a_file/x.prt"], ["--output", "a_file", "not a directory"]),
    (["sh", "light", "directional", "-o", "a_file/x.json"], ["--output", "a_file"]),
    (["render", "good.prt", "--light", "sky:1,1,1", "-o", "a_file/x.png"], ["a_file"]),
    (["export", "good.prt", "--web", "a_file"], ["--web", "a_file"]),
    # resource limits: refused with the estimate and the limit, before allocating
    (["bake", "plane.toml", "-q", "--texels", "8192x8192", "-o", "t.prt"], ["--texels 8192x8192", "limit"]),
    (["render", "good.prt", "--light", "sky:1,1,1", "--width", "16384", "--height", "16384", "-o", "r.png"],
     ["16384x16384", "--width", "limit"]),
    (["bake", "huge_div.toml", "-q", "-o", "t.prt"], ["huge_div.toml", "divisions", "limit"]),
    (["info", "claims_9e12.prt"], ["claims_9e12.prt", "transfer", "(1000000000000, 1, 9)"]),
    (["bake", "deep.json", "-q", "-o", "t.prt"], ["deep.json", "nested"]),
    (["sh", "project", "huge.hdr", "-o", "p.json"], ["huge.hdr", "32000 x 16000", "--max-pixels"]),
    # crafted containers: types, not only shapes
    (["info", "hdr_list.prt"], ["hdr_list.prt", "list"]),
    (["info", "meta_null.prt"], ["meta_null.prt", "metadata", "null"]),
    (["info", "meta_list.prt"], ["meta_list.prt", "metadata", "list"]),
    (["render", "str_array.prt", "--light", "sky:1,1,1", "-o", "r.png"], ["str_array.prt", "positions"]),
    (["info", "nan_pos.prt"], ["nan_pos.prt", "positions", "NaN"]),
    (["info", "complex.prt"], ["complex.prt", "transfer"]),
    (["info", "int8.prt"], ["int8.prt", "transfer", "int8"]),
    # values accepted but wrong
    (["bake", "neg_sphere.toml", "-q", "-o", "t.prt"], ["neg_sphere.toml", "thing", "radius"]),
    (["bake", "neg_box.toml", "-q", "-o", "t.prt"], ["neg_box.toml", "size"]),
    (["bake", "inward.toml", "-q", "-o", "t.prt"], ["inward.toml", "inward"]),
    (["bake", "frac_div.toml", "-q", "-o", "t.prt"], ["frac_div.toml", "divisions", "2.5"]),
    (["export", "good.prt", "--clusters", "0", "--gltf", "g.glb"], ["--clusters"]),
    (["view", "good.prt", "--clusters", "0"], ["--clusters"]),
    (["view", "good.prt", "--vectors", "-1"], ["--vectors"]),
    # messages that name the file or option
    (["bake", "nan_mesh.toml", "-q", "-o", "t.prt"], ["nan_mesh.toml", os.path.join("sub", "nan.obj"), "NaN"]),
    (["bake", "red.toml", "-q", "-o", "t.prt"], ["red.toml", "thing", "albedo", "'red'"]),
    (["render", "good.prt", "--light", "+", "-o", "r.png"], ["light '+'", "empty term"]),
    (["sh", "light", "cone", "--angle", "nan", "-o", "c.json"], ["--angle", "degrees"]),
    (["bake", "empty.gltf", "-q", "-o", "t.prt"], ["empty.gltf", "empty"]),
    (["render", "good.prt", "--light", "huge_coeffs.json", "-o", "r.png"], ["huge_coeffs.json", "coefficient"]),
    (["render", "good.prt", "--light", "sky:1,1,1", "--fov", "inf", "-o", "r.png"], ["--fov", "finite"]),
    (["bake", "mesh_int.toml", "-q", "-o", "t.prt"], ["mesh_int.toml", "`mesh` must be a string"]),
    (["bake", "matrix_str.toml", "-q", "-o", "t.prt"], ["matrix_str.toml", "matrix"]),
    (["bake", "albedo_bool.toml", "-q", "-o", "t.prt"], ["albedo_bool.toml", "albedo", "True"]),
    # bake options are checked before the scene is read (no repair notes before the error)
    (["bake", "plane.toml", "--order", "0", "-o", "t.prt"], ["--order"]),
    (["bake", "plane.toml", "--tmin", "-1", "-o", "t.prt"], ["--tmin"]),
    (["bake", "plane.toml", "--texels", "0x5", "-o", "t.prt"], ["--texels", "0x5"]),
]


def _listing(folder):
    return sorted(str(p.relative_to(folder)) for p in folder.rglob("*"))


def _run(argv, capsys):
    rc = main(argv)
    err = capsys.readouterr().err
    return rc, err


@pytest.mark.parametrize("argv, words", CASES, ids=[" ".join(c[0])[:60] for c in CASES])
def test_bad_input_one_line_exit_2_nothing_written(bad_inputs, monkeypatch, capsys, argv, words):
    monkeypatch.chdir(bad_inputs)
    monkeypatch.setenv("PRTKIT_PROGRESS", "0")
    monkeypatch.setenv("PRTKIT_MAX_MEMORY", "4G")   # the same limit on any test machine
    before = _listing(bad_inputs)
    rc, err = _run(argv, capsys)
    lines = err.strip().splitlines()
    assert rc == 2, err
    assert len(lines) == 1 and lines[0].startswith("prtkit: error: "), err
    assert "Traceback" not in err
    for w in words:
        assert w in lines[0], (w, lines[0])
    assert _listing(bad_inputs) == before   # no output, no temporary file


def test_unexpected_error_is_one_line_and_asks_for_a_report(monkeypatch, capsys):
    """Any exception that is not ours: one line, "please report", exit 1; PRTKIT_DEBUG=1 shows it raw."""
    import prtkit.lighting as lighting

    def broken(*args, **kwargs):
        raise TypeError("boom inside")

    monkeypatch.setattr(lighting, "directional_light", broken)
    monkeypatch.delenv("PRTKIT_DEBUG", raising=False)
    rc, err = _run(["sh", "light", "directional", "-o", "never.json"], capsys)
    assert rc == 1
    assert err.strip().count("\n") == 0 and "please report" in err and "TypeError: boom inside" in err
    assert "Traceback" not in err
    monkeypatch.setenv("PRTKIT_DEBUG", "1")
    with pytest.raises(TypeError, match="boom inside"):
        main(["sh", "light", "directional", "-o", "never.json"])


@pytest.mark.parametrize("code, name", [(errno.ENOSPC, "No space left on device"), (errno.EPERM, "Operation not permitted"),
                                        (errno.EROFS, "Read-only file system")])
def test_write_errors_name_the_output_not_the_temporary_file(tmp_path, monkeypatch, capsys, code, name):
    """A full disk, EPERM or a read-only file system at the final write: one line naming the output."""
    real_replace = os.replace

    def failing_replace(src, dst):
        if os.path.basename(str(src)).startswith(".out."):
            raise OSError(code, os.strerror(code), str(src))
        return real_replace(src, dst)

    monkeypatch.setattr(os, "replace", failing_replace)
    out = tmp_path / "out.json"
    rc, err = _run(["sh", "light", "directional", "-o", str(out)], capsys)
    assert rc == 2
    assert err.strip() == f"prtkit: error: {out}: cannot write ({os.strerror(code)})"
    assert _listing(tmp_path) == []


def test_unwritable_folder_is_refused_before_the_work(tmp_path, monkeypatch, capsys):
    """The writability check runs when the command line is parsed (os.access is faked: tests may run as root)."""
    real_access = os.access
    monkeypatch.setattr(os, "access", lambda p, mode, **kw: False if str(p) == str(tmp_path) else
                        real_access(p, mode, **kw))
    called = []
    import prtkit.lighting as lighting

    monkeypatch.setattr(lighting, "directional_light", lambda *a, **k: called.append(1))
    rc, err = _run(["sh", "light", "directional", "-o", str(tmp_path / "x.json")], capsys)
    assert rc == 2 and "permission denied" in err and "--output" in err
    assert called == []


def test_ascii_stl_with_a_latin1_byte_bakes(tmp_path, monkeypatch, capsys):
    """An ASCII STL whose name has one non-UTF-8 byte used to need charset_normalizer."""
    stl = tmp_path / "t.stl"
    stl.write_bytes(b"solid caf\xe9\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 0 1 0\n"
                    b"endloop\nendfacet\nendsolid\n")
    from prtkit.io.meshes import load_mesh_file

    (part,) = load_mesh_file(stl)
    assert part.vertices.tolist() == [[0, 0, 0], [1, 0, 0], [0, 1, 0]]
    assert part.faces.tolist() == [[0, 1, 2]]
