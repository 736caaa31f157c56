"""The Flower runtime: :mod:`.runtime` delivers the server's tasks over a Flower ``Grid``, in
the records of :mod:`.wire`; :mod:`.secagg` runs SecAgg+ rounds through Flower's own workflow."""
