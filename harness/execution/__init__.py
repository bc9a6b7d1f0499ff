"""Running a case with one code and one tangential model: the native runner
(`demv run`) or a reference code through reference/. Above reference/, below
everything that compares, verifies or reports."""
