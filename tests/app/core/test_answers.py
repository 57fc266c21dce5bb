"""The answer reader's tables, as a port of it (the web page's) is given them."""

import unicodedata

from app.core.answers import normalised, reading_tables

# Every character a student may type that the reader turns into something else.
CANDIDATES = "−–×·⋅÷⁄^π²³" + "".join(chr(c) for c in [*range(0xBC, 0xBF), *range(0x2150, 0x215F)])


def test_the_tables_hold_every_character_the_reader_replaces_and_what_it_becomes():
    tables = reading_tables()
    pairs = dict(tables["symbols"]) | dict(tables["powers"])
    vulgar = tables["vulgar"]
    for character in CANDIDATES:
        read = normalised(f"2{character}3")
        if read == f"2{unicodedata.normalize('NFKC', character)}3":
            continue
        if character in vulgar:
            assert read == f"2({vulgar[character]})3", character
        else:
            assert character in pairs and read == f"2{pairs[character]}3", character
    assert normalised("30°") == f"(30*{tables['degree']})"
