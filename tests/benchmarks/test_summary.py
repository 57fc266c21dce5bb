"""make bench writes each benchmark's table into docs/benchmarks.md, and only those it ran."""

from benchmarks import summary

PAGE = """# Benchmarks

## Matrices

<!-- make bench: batch_matrices.py -->
From an old run.

| old table |
<!-- /make bench -->

## The window

<!-- make bench: animation_fps.py -->
From an older run.

| the window's old table |
<!-- /make bench -->
"""


def test_a_run_replaces_the_tables_of_the_benchmarks_it_measured():
    rows = [summary.Row("batch_matrices.py", "one matrix", "≥ 1.0", "1.50 [1.20–1.70]")]
    page = summary.updated_page(PAGE, "From the new run.", rows)
    assert "| one matrix | ≥ 1.0 | 1.50 [1.20–1.70] |" in page
    assert "| old table |" not in page and "From an old run." not in page
    matrices = page.index("From the new run.")
    assert page.index("## Matrices") < matrices < page.index("## The window")


def test_the_tables_of_benchmarks_not_run_stay_as_they_were():
    rows = [summary.Row("batch_matrices.py", "one matrix", "≥ 1.0", "1.50 [1.20–1.70]")]
    page = summary.updated_page(PAGE, "From the new run.", rows)
    assert "From an older run.\n\n| the window's old table |" in page


def test_a_benchmark_new_to_the_page_gets_a_heading_and_table_at_its_end():
    rows = [summary.Row("gif_export.py", "GIF export", "≤ 1.2", "1.06 [0.97–1.22]")]
    page = summary.updated_page(PAGE, "From the new run.", rows)
    assert page.index("## `benchmarks/gif_export.py`") > page.index("the window's old table")
    assert page.endswith("| GIF export | ≤ 1.2 | 1.06 [0.97–1.22] |\n<!-- /make bench -->\n")
    assert summary.updated_page(page, "From the new run.", rows) == page


def test_a_row_belongs_to_the_benchmark_that_records_it(monkeypatch):
    monkeypatch.setattr(summary, "ROWS", [])
    summary.record("a measure", "", "1.00 [1.00–1.00]")
    assert summary.ROWS[0].benchmark == "test_summary.py"


def test_the_page_in_docs_has_a_table_for_every_benchmark_that_records_rows():
    text = summary.PAGE.read_text(encoding="utf-8")
    for name in ("batch_matrices", "rotate_points", "animation_fps", "big_model", "app_start"):
        assert f"<!-- make bench: {name}.py -->" in text
    assert "<!-- make bench: gif_export.py -->" in text


def test_write_page_writes_the_run_into_the_file(tmp_path, monkeypatch):
    path = tmp_path / "benchmarks.md"
    path.write_text(PAGE, encoding="utf-8")
    monkeypatch.setattr(summary, "ROWS", [])
    summary.record("one matrix", "≥ 1.0", "2.00 [1.00–3.00]", benchmark="batch_matrices.py")
    summary.write_page("From the run just made.", path)
    assert "From the run just made.\n\n| measure |" in path.read_text(encoding="utf-8")
