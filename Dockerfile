# One image for the API and the workers; the command picks the role.
FROM python:3.11-slim
ENV PYTHONDONTWRITEBYTECODE=1 PYTHONUNBUFFERED=1 GEARVIB_DATA_DIR=/data
WORKDIR /srv/gearvib
COPY pyproject.toml README.md ./
COPY gearvib ./gearvib
COPY app ./app
COPY worker ./worker
COPY frontend ./frontend
COPY examples ./examples
RUN pip install --no-cache-dir .
EXPOSE 8000
CMD ["gearvib", "serve", "--host", "0.0.0.0", "--port", "8000"]
