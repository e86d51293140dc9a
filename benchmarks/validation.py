"""The validation throws of the diagnostic benchmarks.

Every benchmark that chooses or compares settings runs on these seeded throws, never on the
test throws (``evaluate.test_seed``), so nothing reported in Table I is tuned on what it is
measured on.  Import as ``from validation import VALIDATION_SEED`` (the benchmarks run as
scripts from this folder).
"""

VALIDATION_SEED = 4242
