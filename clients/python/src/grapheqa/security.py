"""How a client reaches a server: plaintext or TLS (optionally mutual), and a bearer token.

Mirrors the Rust side (`grapheqa_runtime::security`): `http://` URLs are plaintext, `https://`
URLs use TLS with the CA file given (or the system roots), a token travels as
`authorization: Bearer <token>` metadata on every call.
"""

from __future__ import annotations

import dataclasses
import pathlib
from urllib.parse import urlsplit

import grpc

#: The servers' message limit (`grapheqa_proto::MAX_MESSAGE_BYTES`): frames are large.
MAX_MESSAGE_BYTES = 16 * 1024 * 1024

CHANNEL_OPTIONS = [
    ("grpc.max_receive_message_length", MAX_MESSAGE_BYTES),
    ("grpc.max_send_message_length", MAX_MESSAGE_BYTES),
]


@dataclasses.dataclass(frozen=True)
class Security:
    """TLS files and a token; all optional (plaintext, no token)."""

    #: PEM CA of the server's certificate (use with an https:// URL).
    ca: pathlib.Path | str | None = None
    #: PEM client certificate and key, for servers that require mutual TLS.
    cert: pathlib.Path | str | None = None
    key: pathlib.Path | str | None = None
    #: Server name to verify instead of the URL's host.
    domain: str | None = None
    #: The bearer token.
    token: str | None = None

    def __post_init__(self) -> None:
        if (self.cert is None) != (self.key is None):
            raise ValueError("cert and key: give both for mutual TLS, or neither")
        if self.token is not None and not self.token.strip():
            raise ValueError("token: empty")

    def metadata(self) -> list[tuple[str, str]]:
        """Call metadata carrying the token, if any."""
        return [("authorization", f"Bearer {self.token.strip()}")] if self.token else []

    def channel(self, url: str) -> grpc.Channel:
        """A channel to `url` (`http://host:port`, `https://host:port` or bare `host:port`)."""
        target, tls = parse_url(url)
        if not tls:
            if self.ca or self.cert:
                raise ValueError(f"url {url!r}: TLS files given for a plaintext http:// URL")
            return grpc.insecure_channel(target, options=CHANNEL_OPTIONS)
        credentials = grpc.ssl_channel_credentials(
            root_certificates=_read(self.ca, "ca"),
            private_key=_read(self.key, "key"),
            certificate_chain=_read(self.cert, "cert"),
        )
        options = list(CHANNEL_OPTIONS)
        if self.domain:
            options.append(("grpc.ssl_target_name_override", self.domain))
        return grpc.secure_channel(target, credentials, options=options)


def parse_url(url: str) -> tuple[str, bool]:
    """(`host:port`, uses TLS) for a server URL."""
    if "://" not in url:
        return url, False
    parts = urlsplit(url)
    if parts.scheme not in ("http", "https"):
        raise ValueError(f"url {url!r}: scheme must be http or https")
    if not parts.hostname or parts.port is None:
        raise ValueError(f"url {url!r}: expected scheme://host:port")
    host = f"[{parts.hostname}]" if ":" in parts.hostname else parts.hostname
    return f"{host}:{parts.port}", parts.scheme == "https"


def _read(path: pathlib.Path | str | None, field: str) -> bytes | None:
    if path is None:
        return None
    try:
        return pathlib.Path(path).read_bytes()
    except OSError as e:
        raise ValueError(f"{field}: cannot read {path}: {e}") from e
