"""Models whose names VTK cannot take: staged under ASCII names, with the files they name."""

import json
import os
import struct
import sys
from pathlib import Path

import pytest

from app.io.gltf_check import GltfRefused, check_gltf
from app.io.mesh_files import read_mesh
from app.io.staging import needs_staging, stage
from tests.app.io.test_hostile_models import gltf

pytestmark = pytest.mark.skipif(
    sys.platform == "win32" or os.fsencode("\udce9") != b"\xe9",
    reason="only a POSIX file system keeps names that are not UTF-8",
)


def _not_utf8(folder: Path, name: bytes) -> Path:
    """``folder / name`` for a name of raw bytes, as Python keeps it (with lone surrogates)."""
    return Path(os.fsdecode(os.fsencode(folder) + b"/" + name))


def test_a_gltf_whose_own_name_and_folder_are_not_utf8_loads_with_its_buffer(tmp_path):
    folder = _not_utf8(tmp_path, b"mod\xe8les")
    (folder / "parts").mkdir(parents=True)
    made = gltf(folder, "parts/mesh%20data.bin")
    (folder / "mesh.bin").rename(folder / "parts" / "mesh data.bin")
    model = _not_utf8(folder, b"mod\xe9le.gltf")
    made.rename(model)
    assert needs_staging(model)
    mesh = read_mesh(model)
    assert mesh.n_points == 3 and mesh.n_cells == 1


def test_a_glb_whose_name_is_not_utf8_loads_from_its_own_chunk(tmp_path):
    document = json.loads(gltf(tmp_path).read_text(encoding="utf-8"))
    data = (tmp_path / "mesh.bin").read_bytes()
    del document["buffers"][0]["uri"]
    text = json.dumps(document).encode()
    text += b" " * (-len(text) % 4)
    body = struct.pack("<II", len(text), 0x4E4F534A) + text
    body += struct.pack("<II", len(data), 0x004E4942) + data
    model = _not_utf8(tmp_path, b"\xff\xfe.glb")
    model.write_bytes(b"glTF" + struct.pack("<II", 2, 12 + len(body)) + body)
    assert read_mesh(model).n_points == 3


def test_the_staged_model_never_takes_the_name_of_a_file_it_names(tmp_path):
    model = _not_utf8(tmp_path, b"caf\xe9.gltf")
    (tmp_path / "model.gltf").write_bytes(b"a buffer named like the staged model")
    model.write_text("{}", encoding="utf-8")
    staging = tmp_path / "staging"
    staging.mkdir()
    staged = stage(model, staging, ["model.gltf"])
    assert staged.name == "model1.gltf" and staged.read_text(encoding="utf-8") == "{}"
    assert (staging / "model.gltf").read_bytes() == b"a buffer named like the staged model"
    with pytest.raises(ValueError, match="expected a relative path inside the folder"):
        stage(model, tmp_path / "staging", ["../secret.bin"])


def test_a_name_in_utf8_is_given_to_vtk_as_it_is(tmp_path):
    model = tmp_path / "modèle.gltf"
    assert not needs_staging(model) and stage(model, tmp_path, ["mesh.bin"]) == model


def test_the_file_checked_is_the_one_vtk_opens_once_decoded(tmp_path):
    # VTK decodes %2520 to %20 and opens 'a%20b.bin'; a second decoding would check 'a b.bin'.
    folder = tmp_path / "model"
    folder.mkdir()
    (tmp_path / "secret.bin").write_bytes(bytes(64))
    model = gltf(folder, "a%2520b.bin")
    (folder / "mesh.bin").rename(folder / "a b.bin")
    os.symlink(tmp_path / "secret.bin", folder / "a%20b.bin")
    with pytest.raises(GltfRefused, match="got a link that points outside it"):
        check_gltf(model, 1000)
    (folder / "a%20b.bin").unlink()
    (folder / "a b.bin").rename(folder / "a%20b.bin")
    assert check_gltf(model, 1000) == ("a%20b.bin",)
