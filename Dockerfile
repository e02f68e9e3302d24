# One image for the API and the workers; the command picks the role.
# Stage 1 builds the wheel (code, dashboard, examples, migrations); stage 2 installs only it.
FROM python:3.11-slim AS wheel
WORKDIR /src
COPY pyproject.toml setup.py MANIFEST.in README.md ./
COPY gearvib ./gearvib
COPY app ./app
COPY worker ./worker
COPY frontend ./frontend
COPY examples ./examples
RUN pip wheel --no-cache-dir --no-deps --wheel-dir /wheels .

FROM python:3.11-slim
ENV PYTHONDONTWRITEBYTECODE=1 PYTHONUNBUFFERED=1 GEARVIB_DATA_DIR=/data
COPY --from=wheel /wheels /wheels
RUN pip install --no-cache-dir /wheels/gearvib-*.whl && rm -rf /wheels
# Served from the installed package: no source tree in the image.
WORKDIR /data
EXPOSE 8000
CMD ["gearvib", "serve", "--host", "0.0.0.0", "--port", "8000"]
