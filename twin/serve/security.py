"""Who may connect to a served twin and how: the endpoint's address, users and passwords, the certificate.

Without `--users` every client may read, write and call (on loopback: the machine's own users). With a
users file a client must log in to write or call; an anonymous one may still browse, read and subscribe.
With `--cert`/`--key` the server offers only the Basic256Sha256 sign-and-encrypt policy.
"""

from __future__ import annotations

import hashlib
import hmac
import ipaddress
import socket
import tomllib
from pathlib import Path
from typing import TYPE_CHECKING, Any
from urllib.parse import urlparse

from asyncua import ua
from asyncua.crypto.permission_rules import USER_TYPES, PermissionRuleset, User, UserRole

from twin.errors import TwinError

if TYPE_CHECKING:
    from asyncua.server.internal_server import InternalServer

APP_URI = "urn:conveyor-twin:server"
DEFAULT_ENDPOINT = "opc.tcp://127.0.0.1:4840"
SHA256 = "sha256:"  # a users file's password written as sha256:<hex digest> instead of in clear
_WRITES = {
    ua.NodeId(ua.Int32(ua.ObjectIds.WriteRequest_Encoding_DefaultBinary)),
    ua.NodeId(ua.Int32(ua.ObjectIds.CallRequest_Encoding_DefaultBinary)),
}


def parse_endpoint(url: str) -> tuple[str, int, bool]:
    """`opc.tcp://HOST:PORT` as (host, port, whether it is loopback), or a one-line refusal."""
    parsed = urlparse(url)
    try:
        port = parsed.port
    except ValueError:
        port = None
    if parsed.scheme != "opc.tcp" or not parsed.hostname or port is None or not 0 < port < 65536:
        raise TwinError(f"--endpoint {url!r}: allowed: opc.tcp://HOST:PORT, e.g. {DEFAULT_ENDPOINT}")
    host = parsed.hostname
    if parsed.path not in ("", "/"):
        raise TwinError(f"--endpoint {url!r}: a path is not served; allowed: opc.tcp://HOST:PORT")
    try:
        loopback = ipaddress.ip_address(host).is_loopback
    except ValueError:  # a name: loopback when it resolves only to loopback addresses
        try:
            addresses = {str(info[4][0]) for info in socket.getaddrinfo(host, port)}
        except OSError:
            raise TwinError(f"--endpoint {url!r}: cannot resolve {host!r}") from None
        loopback = all(ipaddress.ip_address(a.split("%")[0]).is_loopback for a in addresses)
    return host, port, loopback


def load_users(path: Path) -> dict[str, str]:
    """A users file: a TOML table `[users]` of `name = "password"` (or `"sha256:<hex>"`), checked."""
    try:
        data = tomllib.loads(path.read_text())
    except FileNotFoundError:
        raise TwinError(f"--users {path}: no such file") from None
    except (OSError, UnicodeDecodeError, tomllib.TOMLDecodeError) as exc:
        raise TwinError(f"--users {path}: cannot read it ({exc})") from None
    users = data.get("users")
    if not isinstance(users, dict) or not users or set(data) != {"users"}:
        raise TwinError(f'--users {path}: allowed: one [users] table of name = "password" lines')
    for name, password in users.items():
        if not isinstance(password, str) or not password:
            raise TwinError(f"--users {path}: users.{name}: allowed: a non-empty password string")
    return dict(users)


class PasswordUsers:
    """The users file's users: a right password logs in as a User, a wrong one is refused, none is Anonymous."""

    def __init__(self, users: dict[str, str]) -> None:
        self.users = users

    def get_user(
        self, iserver: InternalServer, username: str | None = None, password: str | None = None, certificate: Any = None
    ) -> User | None:
        if username is None:
            return User(role=UserRole.Anonymous)
        stored = self.users.get(username)
        if stored is None or password is None:
            return None
        if stored.startswith(SHA256):
            given, stored = hashlib.sha256(password.encode()).hexdigest(), stored[len(SHA256) :].lower()
        else:
            given = password
        return User(role=UserRole.User, name=username) if hmac.compare_digest(given, stored) else None


class ReadOnlyAnonymous(PermissionRuleset):
    """Logged-in users may do what a client does; anonymous ones everything but write and call."""

    def __init__(self) -> None:
        allowed = {ua.NodeId(ua.Int32(i)) for i in USER_TYPES}
        self._allowed = {UserRole.Admin: allowed, UserRole.User: allowed, UserRole.Anonymous: allowed - _WRITES}

    def check_validity(self, user: User, action_type_id: ua.NodeId, body: Any) -> bool:
        return action_type_id in self._allowed.get(user.role, set())


def make_certificate(folder: Path, host: str = "127.0.0.1") -> tuple[Path, Path]:
    """A self-signed server certificate (DER) and its private key (PEM) in `folder`, for --cert and --key."""
    from asyncua.crypto.cert_gen import (
        dump_private_key_as_pem,
        generate_private_key,
        generate_self_signed_app_certificate,
    )
    from cryptography import x509
    from cryptography.hazmat.primitives.serialization import Encoding
    from cryptography.x509.oid import ExtendedKeyUsageOID

    folder.mkdir(parents=True, exist_ok=True)
    key = generate_private_key()
    names: list[x509.GeneralName] = [x509.UniformResourceIdentifier(APP_URI), x509.DNSName(socket.gethostname())]
    try:
        names.append(x509.IPAddress(ipaddress.ip_address(host)))
    except ValueError:
        names.append(x509.DNSName(host))
    cert = generate_self_signed_app_certificate(
        key, "Conveyor Twin", {}, names, extended=[ExtendedKeyUsageOID.SERVER_AUTH, ExtendedKeyUsageOID.CLIENT_AUTH]
    )
    cert_path, key_path = folder / "server-cert.der", folder / "server-key.pem"
    key_path.write_bytes(dump_private_key_as_pem(key))
    key_path.chmod(0o600)
    cert_path.write_bytes(cert.public_bytes(Encoding.DER))
    return cert_path, key_path
