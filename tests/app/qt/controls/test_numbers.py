"""The panels' spellings of numbers: the one formatter with a true minus, and folded entries."""

from app.qt.controls.numbers import folded_entry, in_eps, is_decimal, number, vector


def test_the_panels_show_noise_as_zero_with_a_true_minus_elsewhere():
    assert number(-5.551115123125783e-17) == "0.0000"
    assert number(-0.5) == "−0.5000"
    assert number(-0.0, significant=4) == "0"
    assert vector((2.220446049250313e-16, -1.0, 0.5)) == "(0.0000, −1.0000, 0.5000)"
    assert in_eps(4.440892098500626e-16) == "4.4e−16 (2.0 ε)"


def test_an_exact_entry_is_told_from_a_decimal():
    assert is_decimal("−0.5000") and is_decimal("1")
    assert not is_decimal("−√3/2") and not is_decimal("1/3")
    assert folded_entry("(1 + √3)/3", 2) == "(1+√3)\n/3"


def test_an_exact_entry_folds_tight_then_onto_two_lines():
    from app.qt.controls.numbers import folded_entry

    assert folded_entry("(1 + √3)/3", 0) == "(1 + √3)/3"
    assert folded_entry("(1 + √3)/3", 1) == "(1+√3)/3"
    assert folded_entry("(3 − 2√3)/3", 2) == "(3−2√3)\n/3"
    assert folded_entry("−√3/2", 2) == "−√3/2", "a short entry keeps its one line"
    assert folded_entry("−0.5000", 2) == "−0.5000"
