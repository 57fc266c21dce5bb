"""VTK XML files that name other files: the multi-file kinds and entities never reach VTK.

Across modules: ``app.io.mesh_headers``' check before parsing and
``app.io.mesh_files``' reads.
"""

import os
from pathlib import Path

import pytest
import pyvista as pv

from app.io.mesh_files import ModelLoadError, check_file, read_mesh
from app.io.mesh_headers import MeshRefused, check_before_parsing

PIECES = """<?xml version="1.0"?>
<VTKFile type="PPolyData" version="0.1" byte_order="LittleEndian">
  <PPolyData GhostLevel="0">
    <PPoints><PDataArray type="Float32" NumberOfComponents="3"/></PPoints>
    <Piece Source="{source}"/>
  </PPolyData>
</VTKFile>
"""


@pytest.fixture
def outside(tmp_path):
    """A FIFO outside the model's folder: a reader that opened it would block, not return."""
    if not hasattr(os, "mkfifo"):
        pytest.skip("this system cannot make a FIFO")
    os.mkfifo(tmp_path / "outside.vtp")
    folder = tmp_path / "model"
    folder.mkdir()
    return folder


@pytest.mark.parametrize("suffix", [".pvtp", ".vtu", ".pvtu", ".vtm", ".vtmb", ".pvd"])
def test_the_multi_file_kinds_are_not_accepted(tmp_path, suffix):
    path = tmp_path / f"pieces{suffix}"
    path.write_text(PIECES.format(source="../../etc/passwd"), encoding="utf-8")
    with pytest.raises(ModelLoadError, match=f"unsupported format, .* got {suffix}; export it"):
        check_file(path)


def test_a_vtp_holding_pieces_elsewhere_is_refused_naming_the_piece(outside):
    path = outside / "pieces.vtp"
    path.write_text(PIECES.format(source="../outside.vtp"), encoding="utf-8")
    with pytest.raises(ModelLoadError) as caught:
        read_mesh(path)
    message = str(caught.value)
    assert message.startswith("pieces.vtp: refused: expected a VTKFile of type 'PolyData', got ")
    assert """'PPolyData', which names Source="../outside.vtp";""" in message


@pytest.mark.parametrize(
    ("prolog", "quoted"),
    [
        ('<!DOCTYPE VTKFile [<!ENTITY x SYSTEM "{target}">]>', '<!ENTITY x SYSTEM "{target}">'),
        ('<!DOCTYPE VTKFile SYSTEM "{target}">', '<!DOCTYPE VTKFile SYSTEM "{target}">'),
    ],
)
def test_a_vtp_declaring_an_entity_or_doctype_is_refused_naming_it(outside, prolog, quoted):
    path = outside / "entity.vtp"
    pv.Triangle().save(path, binary=False)
    target = str(outside.parent / "outside.vtp")
    text = path.read_text(encoding="utf-8")
    header, rest = text.split("\n", 1)
    path.write_text(f"{header}\n{prolog.format(target=target)}\n{rest}", encoding="utf-8")
    with pytest.raises(MeshRefused) as caught:
        check_before_parsing(path, 1000, 1000)
    assert quoted.format(target=target)[:60] in str(caught.value)


def test_a_plain_vtp_is_still_read(tmp_path):
    path = tmp_path / "plain.vtp"
    pv.Sphere(theta_resolution=8, phi_resolution=8).save(path)
    assert check_before_parsing(Path(path), 1000, 1000) == ()
    path.write_text("<?xml version='1.0'?>\n<!-- -->\n" + " " * 70000, encoding="utf-8")
    with pytest.raises(MeshRefused, match=r'expected <VTKFile type="PolyData"> in its first'):
        check_before_parsing(path, 1000, 1000)
