"""Environment adapters: the real ALFWorld text engine behind a small Gymnasium-like contract."""
