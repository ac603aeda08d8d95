"""Durable analysis jobs: the jobs table, the API (start 202 / list / get / cancel / Server-Sent Events),
and the runners — embedded threads of ``dmhub serve`` or Celery workers of ``dmhub worker`` — that run
the same job function by id under a lease (see :mod:`dmhub.jobs.execution`). Job kinds plug in through
:mod:`dmhub.jobs.registry`."""
