"""Makes ``tests.support`` importable from any test module."""
