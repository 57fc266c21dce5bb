"""The simulation of colour-vision deficiencies and CIEDE2000, against published values."""

import numpy as np
import pytest

from app.core import colour_vision as cv
from app.core.palette import rgb

#: Sharma, Wu and Dalal (2005), Table 1: L*a*b* pairs and their CIEDE2000.
SHARMA = [
    ((50.0000, 2.6772, -79.7751), (50.0000, 0.0000, -82.7485), 2.0425),
    ((50.0000, 3.1571, -77.2803), (50.0000, 0.0000, -82.7485), 2.8615),
    ((50.0000, 2.8361, -74.0200), (50.0000, 0.0000, -82.7485), 3.4412),
    ((50.0000, -1.3802, -84.2814), (50.0000, 0.0000, -82.7485), 1.0000),
    ((50.0000, -1.1848, -84.8006), (50.0000, 0.0000, -82.7485), 1.0000),
    ((50.0000, -0.9009, -85.5211), (50.0000, 0.0000, -82.7485), 1.0000),
    ((50.0000, 0.0000, 0.0000), (50.0000, -1.0000, 2.0000), 2.3669),
    ((50.0000, -1.0000, 2.0000), (50.0000, 0.0000, 0.0000), 2.3669),
    ((50.0000, 2.4900, -0.0010), (50.0000, -2.4900, 0.0009), 7.1792),
    ((50.0000, 2.4900, -0.0010), (50.0000, -2.4900, 0.0010), 7.1792),
    ((50.0000, 2.4900, -0.0010), (50.0000, -2.4900, 0.0011), 7.2195),
    ((50.0000, 2.4900, -0.0010), (50.0000, -2.4900, 0.0012), 7.2195),
    ((50.0000, -0.0010, 2.4900), (50.0000, 0.0009, -2.4900), 4.8045),
    ((50.0000, -0.0010, 2.4900), (50.0000, 0.0010, -2.4900), 4.8045),
    ((50.0000, -0.0010, 2.4900), (50.0000, 0.0011, -2.4900), 4.7461),
    ((50.0000, 2.5000, 0.0000), (50.0000, 0.0000, -2.5000), 4.3065),
    ((50.0000, 2.5000, 0.0000), (73.0000, 25.0000, -18.0000), 27.1492),
    ((50.0000, 2.5000, 0.0000), (61.0000, -5.0000, 29.0000), 22.8977),
    ((50.0000, 2.5000, 0.0000), (56.0000, -27.0000, -3.0000), 31.9030),
    ((50.0000, 2.5000, 0.0000), (58.0000, 24.0000, 15.0000), 19.4535),
    ((50.0000, 2.5000, 0.0000), (50.0000, 3.1736, 0.5854), 1.0000),
    ((50.0000, 2.5000, 0.0000), (50.0000, 3.2972, 0.0000), 1.0000),
    ((50.0000, 2.5000, 0.0000), (50.0000, 1.8634, 0.5757), 1.0000),
    ((50.0000, 2.5000, 0.0000), (50.0000, 3.2592, 0.3350), 1.0000),
    ((60.2574, -34.0099, 36.2677), (60.4626, -34.1751, 39.4387), 1.2644),
    ((63.0109, -31.0961, -5.8663), (62.8187, -29.7946, -4.0864), 1.2630),
    ((61.2901, 3.7196, -5.3901), (61.4292, 2.2480, -4.9620), 1.8731),
    ((35.0831, -44.1164, 3.7933), (35.0232, -40.0716, 1.5901), 1.8645),
    ((22.7233, 20.0904, -46.6940), (23.0331, 14.9730, -42.5619), 2.0373),
    ((36.4612, 47.8580, 18.3852), (36.2715, 50.5065, 21.2231), 1.4146),
    ((90.8027, -2.0831, 1.4410), (91.1528, -1.6435, 0.0447), 1.4441),
    ((90.9257, -0.5406, -0.9208), (88.6381, -0.8985, -0.7239), 1.5381),
    ((6.7747, -0.2908, -2.4247), (5.8714, -0.0985, -2.2286), 0.6377),
    ((2.0776, 0.0795, -1.1350), (0.9033, -0.0636, -0.5514), 0.9082),
]


def test_ciede2000_matches_sharmas_published_pairs():
    first = np.array([pair[0] for pair in SHARMA])
    second = np.array([pair[1] for pair in SHARMA])
    expected = np.array([pair[2] for pair in SHARMA])
    np.testing.assert_allclose(cv.delta_e_2000(first, second), expected, atol=5e-5)
    # The formula is symmetric, and a colour is 0 from itself.
    np.testing.assert_allclose(cv.delta_e_2000(second, first), expected, atol=5e-5)
    np.testing.assert_allclose(cv.delta_e_2000(first, first), 0.0, atol=1e-12)


def test_lab_of_white_black_and_srgb_red():
    np.testing.assert_allclose(cv.lab([1.0, 1.0, 1.0]), [100.0, 0.0, 0.0], atol=1e-6)
    np.testing.assert_allclose(cv.lab([0.0, 0.0, 0.0]), [0.0, 0.0, 0.0], atol=1e-9)
    # The published L*a*b* of sRGB's red primary under D65.
    np.testing.assert_allclose(cv.lab([1.0, 0.0, 0.0]), [53.24, 80.09, 67.20], atol=0.02)


def test_linearising_round_trips_and_follows_the_srgb_curve():
    values = np.linspace(0.0, 1.0, 11)[:, None].repeat(3, axis=1)
    np.testing.assert_allclose(cv.encode(cv.linearise(values)), values, atol=1e-12)
    assert cv.linearise([0.5, 0.5, 0.5])[0] == pytest.approx(0.21404, abs=1e-5)


def test_greys_stay_grey_and_white_stays_white_under_every_deficiency():
    # Each of Machado's rows sums to 1, so the neutral axis is fixed.
    for deficiency in cv.DEFICIENCIES:
        for level in (0.0, 0.3, 1.0):
            grey = np.full(3, level)
            np.testing.assert_allclose(cv.simulate(grey, deficiency), grey, atol=2e-3)


def test_red_and_green_meet_for_deuteranopes_but_not_for_tritanopes():
    red, green = rgb("#d62728"), rgb("#2ca02c")
    assert cv.difference(red, green) > 60
    assert cv.difference(red, green, "deuteranopia") < 20
    assert cv.difference(red, green, "protanopia") < 25
    assert cv.difference(red, green, "tritanopia") > 40


def test_an_image_is_simulated_pixel_by_pixel():
    image = np.zeros((2, 3, 3), dtype=np.uint8)
    image[0, 0] = (214, 39, 40)
    seen = cv.simulate_image(image, "deuteranopia")
    assert seen.shape == image.shape and seen.dtype == np.uint8
    expected = np.round(cv.simulate(np.array([214, 39, 40]) / 255, "deuteranopia") * 255)
    np.testing.assert_array_equal(seen[0, 0], expected)
    np.testing.assert_array_equal(seen[1, 2], (0, 0, 0))


def test_the_closest_pair_names_its_colours():
    distance, i, j = cv.closest_pair([rgb("#000000"), rgb("#ffffff"), rgb("#101010")])
    assert (i, j) == (0, 2)
    assert distance < 10


def test_bad_input_says_what_was_expected():
    with pytest.raises(ValueError, match="deficiency: expected one of protanopia"):
        cv.simulate([0.5, 0.5, 0.5], "monochromacy")
    with pytest.raises(ValueError, match=r"rgb: expected an array of shape \(\.\.\., 3\), got"):
        cv.simulate([0.5, 0.5], "protanopia")
    with pytest.raises(ValueError, match="rgb: expected finite values"):
        cv.lab([np.nan, 0.0, 0.0])
    with pytest.raises(ValueError, match=r"image: expected shape \(height, width, 3\)"):
        cv.simulate_image(np.zeros((4, 4)), "tritanopia")
    with pytest.raises(ValueError, match="colours: expected at least 2, got 1"):
        cv.closest_pair([[0.0, 0.0, 0.0]])
