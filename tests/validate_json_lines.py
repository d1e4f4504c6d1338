#!/usr/bin/env python3
"""Validates every line of a JSON Lines file against a JSON Schema.

    validate_json_lines.py SCHEMA FILE

Exit 0 when every line is a JSON object the schema accepts, 1 otherwise
(each failing line is named with the reason), 2 for bad usage or a schema
that is not itself valid. Needs the jsonschema module (Debian:
python3-jsonschema).
"""
import json
import sys

import jsonschema


def main(argv):
    if len(argv) != 3:
        print(__doc__.strip(), file=sys.stderr)
        return 2
    with open(argv[1], encoding="utf-8") as f:
        schema = json.load(f)
    validator_class = jsonschema.validators.validator_for(schema)
    try:
        validator_class.check_schema(schema)
    except jsonschema.exceptions.SchemaError as error:
        print(f"{argv[1]}: not a valid schema: {error.message}", file=sys.stderr)
        return 2
    validator = validator_class(schema)
    bad = 0
    lines = 0
    with open(argv[2], encoding="utf-8") as f:
        for number, text in enumerate(f, start=1):
            lines += 1
            try:
                instance = json.loads(text)
            except json.JSONDecodeError as error:
                print(f"{argv[2]}:{number}: not JSON: {error}")
                bad += 1
                continue
            for error in sorted(validator.iter_errors(instance), key=lambda e: list(e.path)):
                where = "/".join(str(p) for p in error.absolute_path) or "(line)"
                print(f"{argv[2]}:{number}: {where}: {error.message}")
                bad += 1
    if lines == 0:
        print(f"{argv[2]}: no lines to validate")
        return 1
    if bad:
        return 1
    print(f"{argv[2]}: {lines} lines valid against {argv[1]}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
