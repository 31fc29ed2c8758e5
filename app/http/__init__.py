"""How the process serves HTTP without one client taking it from the others: bodies
limited while they stream (`bodylimit`), the headers every answer carries (`headers`),
uploads, event streams and probe projections admitted per client (`ratelimit`,
`streams`, `projection_gate`), work that grows with its input off the event loop
(`bounded_work`), and uvicorn's timeouts and trusted proxies (`server`)."""
