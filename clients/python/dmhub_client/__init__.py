"""dmhub's Python client for analysis pipelines: :class:`Client` over the generated ``dmhub_api``."""

from dmhub_client.client import ApprovedModel, Client, UploadResult, items
from dmhub_client.errors import DmhubProblem, JobFailed

__all__ = ["ApprovedModel", "Client", "DmhubProblem", "JobFailed", "UploadResult", "items"]
