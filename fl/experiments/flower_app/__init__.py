"""A thin Flower app around the fltp server loop (needs the ``flower`` extra).

* :mod:`.server_app`: a ``ServerApp`` whose main runs :func:`fltp.fl.run_federated` (the
  same strategies, local update and run directory) through
  :class:`fltp.fl.engine.runtimes.flower.runtime.FlowerRuntime`;
* :mod:`.client_app`: a ``ClientApp`` that unpacks a message, calls
  :func:`~fltp.fl.engine.messages.handle_train`/:func:`~fltp.fl.engine.messages.handle_query` and packs
  the reply; its data is chosen by the SuperNode's node config (:mod:`.data`);
* :mod:`.models`: the model description both sides build the same module from;
* :mod:`.simulation`: run a whole federation on this machine (Ray backend).

Nothing here is imported by ``fltp.fl`` itself, so the core install stays free of Flower.
"""
