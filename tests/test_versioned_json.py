"""The header check of llmdp's own JSON files (both location priors): what is wrong and how to
rebuild, in one line, for JSON that does not parse, another format, another version."""

from __future__ import annotations

import json

import pytest

from llmdp.errors import DataError
from llmdp.versioned_json import read_versioned_json

FIX = "rebuild it with `llmdp prior fit`"


def read(text: str) -> dict:
    return read_versioned_json(text, "prior p.json", format="llmdp-x", version=2, fix=FIX)


def test_a_file_of_the_format_and_version_is_read_whole() -> None:
    data = {"format": "llmdp-x", "version": 2, "items": {"mug": 1}}
    assert read(json.dumps(data)) == data


@pytest.mark.parametrize(("text", "message"), [
    ("{", "prior p.json is not valid JSON (Expecting property name enclosed in double quotes: "
          f"line 1 column 2 (char 1)): {FIX}"),
    ("[1, 2]", f"prior p.json is not an llmdp-x file: {FIX}"),
    ('{"format": "other", "version": 2}', f"prior p.json is not an llmdp-x file: {FIX}"),
    ('{"format": "llmdp-x", "version": 1}',
     f"prior p.json has format version 1, this llmdp reads version 2: {FIX}"),
    ('{"format": "llmdp-x"}',
     f"prior p.json has format version None, this llmdp reads version 2: {FIX}"),
])
def test_anything_else_is_one_line_naming_the_problem_and_the_fix(text: str,
                                                                   message: str) -> None:
    with pytest.raises(DataError) as refused:
        read(text)
    assert str(refused.value) == message


def test_both_priors_check_their_header_so() -> None:
    from llmdp.envs.tw_cooking import priors as cooking
    from llmdp.sampling import location_prior

    for module in (cooking, location_prior):
        prior_class = cooking.CookingPrior if module is cooking else location_prior.LocationPrior
        text = json.dumps({"format": module.FORMAT, "version": module.VERSION + 1})
        with pytest.raises(DataError) as refused:
            prior_class.from_json(text, where="the prior")
        assert str(refused.value) == (f"the prior has format version {module.VERSION + 1}, this "
                                      f"llmdp reads version {module.VERSION}: {module.FIX}")
