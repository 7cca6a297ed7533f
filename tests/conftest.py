"""Test-wide settings. Starlette's TestClient sends `Host: testserver`; a service without API keys answers
only to loopback names (the DNS-rebinding guard), so the tests' apps accept that name too."""

import os

os.environ.setdefault("TRUCK_ATC_ALLOWED_HOSTS", '["testserver"]')
