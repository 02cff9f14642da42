"""A client library for accessing uavplan"""

from .client import AuthenticatedClient, Client
from .easy import (
    ApiError,
    SseEvent,
    WebhookError,
    download_export,
    stream_events,
    submit_and_wait,
    upload_terrain,
    verify_webhook,
)

__all__ = (
    "ApiError",
    "AuthenticatedClient",
    "Client",
    "SseEvent",
    "WebhookError",
    "download_export",
    "stream_events",
    "submit_and_wait",
    "upload_terrain",
    "verify_webhook",
)
