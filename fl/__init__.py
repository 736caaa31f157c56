"""Federated learning: the server loop, client selection strategies, the local update, runtimes."""
