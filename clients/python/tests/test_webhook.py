"""verify_webhook against signatures computed here without the hmac module (RFC 2104 over hashlib,
itself checked on RFC 4231's vectors) and against one vector computed with `openssl dgst -hmac`."""

import hashlib
import time

import pytest

from uavplan_client import WebhookError, verify_webhook

SECRET = "whsec_test_3f9a"
BODY = b'{"event":"plan.succeeded","plan_id":"01J0000000000000000000","status":"succeeded"}'
T = 1_797_000_000


def hmac_sha256(key: bytes, message: bytes) -> str:
    """HMAC-SHA256 as RFC 2104 defines it: H((K ^ opad) || H((K ^ ipad) || m))."""
    if len(key) > 64:
        key = hashlib.sha256(key).digest()
    key = key.ljust(64, b"\0")
    inner = hashlib.sha256(bytes(b ^ 0x36 for b in key) + message).digest()
    return hashlib.sha256(bytes(b ^ 0x5C for b in key) + inner).hexdigest()


def sign(secret: str, body: bytes, t: int) -> str:
    return hmac_sha256(secret.encode(), f"{t}.".encode() + body)


def test_the_independent_hmac_gives_rfc_4231_vectors():
    assert hmac_sha256(b"Jefe", b"what do ya want for nothing?") == (
        "5bdcc146bf60754e6a042426089575c75a003f089d2739839dec58b964ec3843"
    )
    assert hmac_sha256(b"\xaa" * 131, b"Test Using Larger Than Block-Size Key - Hash Key First") == (
        "60e431591ee0b67f0d8a26aacbf5b77f8e0bc6213728c5140546040f0ee37f54"
    )


def test_a_vector_computed_with_openssl():
    # printf '%s' '1797000000.{"event":...}' | openssl dgst -sha256 -hmac whsec_test_3f9a
    v1 = "e0bad3a6b278aee669a9ad2685b9f1260ddd356ef08154e266a3cdf51de0098a"
    assert sign(SECRET, BODY, T) == v1
    assert verify_webhook(SECRET, BODY, f"t={T},v1={v1}", now=T) == T


def test_a_good_signature_is_accepted_within_the_tolerance_either_side():
    header = f"t={T},v1={sign(SECRET, BODY, T)}"
    for now in (T, T + 299, T - 299, T + 300):
        assert verify_webhook(SECRET, BODY, header, now=now) == T
    assert verify_webhook(SECRET.encode(), BODY, header, now=T) == T  # bytes secret
    assert verify_webhook(SECRET, BODY, f" t={T} , v1={sign(SECRET, BODY, T).upper()} ", now=T) == T


def test_any_one_of_several_v1_signatures_is_enough_while_a_secret_rotates():
    old, new = "whsec_old", "whsec_new"
    header = f"t={T},v1={sign(old, BODY, T)},v1={sign(new, BODY, T)}"
    assert verify_webhook(old, BODY, header, now=T) == T
    assert verify_webhook(new, BODY, header, now=T) == T
    with pytest.raises(WebhookError, match="no v1 signature matches"):
        verify_webhook("whsec_other", BODY, header, now=T)
    # other schemes are ignored, not trusted
    header = f"t={T},v0={sign(SECRET, BODY, T)},v1={sign(old, BODY, T)}"
    with pytest.raises(WebhookError, match="no v1 signature matches"):
        verify_webhook(SECRET, BODY, header, now=T)


def test_a_tampered_body_is_refused():
    header = f"t={T},v1={sign(SECRET, BODY, T)}"
    for body in (BODY.replace(b"succeeded", b"failed"), BODY + b" ", BODY[:-1], b""):
        with pytest.raises(WebhookError, match="no v1 signature matches"):
            verify_webhook(SECRET, body, header, now=T)


def test_a_wrong_secret_is_refused():
    header = f"t={T},v1={sign(SECRET, BODY, T)}"
    for secret in ("whsec_test_3f9b", SECRET + " ", "", SECRET.upper()):
        with pytest.raises(WebhookError, match="no v1 signature matches"):
            verify_webhook(secret, BODY, header, now=T)


def test_a_stale_or_future_timestamp_is_refused_even_with_a_good_signature():
    header = f"t={T},v1={sign(SECRET, BODY, T)}"
    for now in (T + 301, T - 301, T + 86_400):
        with pytest.raises(WebhookError, match="more than 300 s from now"):
            verify_webhook(SECRET, BODY, header, now=now)
    assert verify_webhook(SECRET, BODY, header, tolerance_s=86_400, now=T + 86_400) == T


def test_without_now_the_clock_decides():
    fresh = int(time.time())
    assert verify_webhook(SECRET, BODY, f"t={fresh},v1={sign(SECRET, BODY, fresh)}") == fresh
    with pytest.raises(WebhookError, match="from now"):  # T is December 2026, more than 300 s ago
        verify_webhook(SECRET, BODY, f"t={T},v1={sign(SECRET, BODY, T)}")


def test_the_timestamp_is_signed_too():
    # the signature of T does not hold for another t, however fresh
    header = f"t={T + 1},v1={sign(SECRET, BODY, T)}"
    with pytest.raises(WebhookError, match="no v1 signature matches"):
        verify_webhook(SECRET, BODY, header, now=T + 1)


@pytest.mark.parametrize(
    "header",
    ["", "v1=abcd", f"t={T}", f"t={T},t={T},v1=00", "t=abc,v1=00", "t=-5,v1=00", f"t={T};v1=00", f"t={T},v1"],
)
def test_a_malformed_header_is_refused(header):
    with pytest.raises(WebhookError):
        verify_webhook(SECRET, BODY, header, now=T)


def test_a_non_hex_or_non_ascii_v1_does_not_match_and_does_not_raise_anything_else():
    for v1 in ("zz", "é" * 64, sign(SECRET, BODY, T)[:-1]):
        with pytest.raises(WebhookError, match="no v1 signature matches"):
            verify_webhook(SECRET, BODY, f"t={T},v1={v1}", now=T)
