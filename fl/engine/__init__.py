"""The federated engine: the server loop, the client side, strategies, aggregation and the
update steps, runtimes and the wire format. It knows nothing of run directories, experiment
configs or the command line (:mod:`fltp.fl.experiments`, :mod:`fltp.fl.cli`)."""
