"""Pure numerics of the disturbance manual: numpy/scipy only.

No FastAPI, SQLAlchemy, pydantic or web code may be imported here. Every public function cites the
manual's section or equation number in its docstring and returns a frozen dataclass whose field names
carry units.
"""
