"""/login and /logout: the API key entered once, kept in a session cookie (see session.py)."""

from __future__ import annotations

from fastapi import APIRouter, Request
from fastapi.responses import HTMLResponse, RedirectResponse, Response

from service.auth import tenant_for
from service.dashboard.render import Pages, read_form
from service.dashboard.session import COOKIE_NAME, safe_next
from service.deps import State


def login_pages(pages: Pages) -> APIRouter:
    router = APIRouter(include_in_schema=False)

    @router.get("/login", response_class=HTMLResponse)
    def login_form(request: Request, state: State, next: str = "/", expired: bool = False) -> Response:
        if not state.key_hashes:
            return RedirectResponse(safe_next(next), status_code=303)
        message = "Your API key is no longer valid: enter a current one." if expired else None
        return pages.render(request, "login.html", {"next": safe_next(next), "error": message}, tenant="")

    @router.post("/login", response_class=HTMLResponse)
    async def login(request: Request, state: State) -> Response:
        pages.check_origin(request)
        form = await read_form(request)
        target = safe_next(form.get("next"))
        if not state.key_hashes:
            return RedirectResponse(target, status_code=303)
        key = form.get("api_key", "").strip()
        if not key or tenant_for(state.key_hashes, f"Bearer {key}") is None:
            context = {"next": target, "error": "api_key: this is not a valid API key of this service"}
            return pages.render(request, "login.html", context, status=401, tenant="")
        response = RedirectResponse(target, status_code=303)
        response.set_cookie(COOKIE_NAME, key, httponly=True, samesite="strict", path="/",
                            secure=request.url.scheme == "https")
        return response

    @router.post("/logout")
    def logout(request: Request) -> Response:
        pages.check_origin(request)
        response = RedirectResponse("/login", status_code=303)
        response.delete_cookie(COOKIE_NAME, path="/")
        return response

    return router
