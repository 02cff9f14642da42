//! Scratch databases for tests and benchmarks: a fresh, empty PostgreSQL database per test (or
//! run), made through any database of the same server.

use tokio_postgres::NoTls;

/// `url` with its database name replaced by `db`.
pub fn with_database(url: &str, db: &str) -> String {
    let (scheme, rest) = url.split_once("://").unwrap_or(("postgres", url));
    let (authority, tail) = rest.split_once('/').unwrap_or((rest, ""));
    let query = tail
        .split_once('?')
        .map(|(_, q)| format!("?{q}"))
        .unwrap_or_default();
    format!("{scheme}://{authority}/{db}{query}")
}

/// Creates a new empty database `<prefix>_<random>` on the server of `url` (whose database only
/// serves to connect) and returns its URL: every test run or test gets its own.
pub async fn create_scratch_database(url: &str, prefix: &str) -> Result<String, String> {
    let name = format!("{prefix}_{}", uuid::Uuid::new_v4().simple());
    let (client, conn) = tokio_postgres::connect(url, NoTls)
        .await
        .map_err(|e| format!("{url}: {e}"))?;
    let driver = tokio::spawn(conn);
    let r = client
        .batch_execute(&format!("CREATE DATABASE {name}"))
        .await;
    drop(client);
    let _ = driver.await;
    r.map_err(|e| format!("CREATE DATABASE {name}: {e}"))?;
    Ok(with_database(url, &name))
}

/// Drops the database of `scratch` (made by [`create_scratch_database`]), connecting through `url`.
pub async fn drop_scratch_database(url: &str, scratch: &str) -> Result<(), String> {
    let name = scratch
        .rsplit('/')
        .next()
        .and_then(|t| t.split('?').next())
        .unwrap_or_default()
        .to_string();
    let (client, conn) = tokio_postgres::connect(url, NoTls)
        .await
        .map_err(|e| e.to_string())?;
    let driver = tokio::spawn(conn);
    let r = client
        .batch_execute(&format!("DROP DATABASE IF EXISTS {name} WITH (FORCE)"))
        .await;
    drop(client);
    let _ = driver.await;
    r.map_err(|e| e.to_string())
}

/// A scratch database that drops itself (`DROP DATABASE … WITH (FORCE)`) when it goes out of
/// scope, also while a test unwinds; derefs to its URL. Declare it before whatever connects to it,
/// so that those are dropped first (FORCE ends any connection still open).
pub struct ScratchDb {
    url: String,
    server: String,
}

impl ScratchDb {
    /// Creates a database `<prefix>_<random>` on the server of `server` (a PostgreSQL URL).
    pub async fn create(server: &str, prefix: &str) -> Result<ScratchDb, String> {
        let url = create_scratch_database(server, prefix).await?;
        Ok(ScratchDb {
            url,
            server: server.to_string(),
        })
    }
}

impl std::ops::Deref for ScratchDb {
    type Target = str;
    fn deref(&self) -> &str {
        &self.url
    }
}

impl std::fmt::Display for ScratchDb {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&self.url)
    }
}

/// Drops the database on a thread of its own with its own runtime: `drop` may run inside a
/// runtime (which cannot be blocked on) or while a test unwinds.
impl Drop for ScratchDb {
    fn drop(&mut self) {
        let (server, url) = (self.server.clone(), self.url.clone());
        let dropped = std::thread::spawn(move || {
            tokio::runtime::Builder::new_current_thread()
                .enable_all()
                .build()
                .map_err(|e| e.to_string())?
                .block_on(drop_scratch_database(&server, &url))
        })
        .join();
        if !matches!(dropped, Ok(Ok(()))) {
            eprintln!(
                "could not drop the scratch database {}: {dropped:?}",
                self.url
            );
        }
    }
}

#[cfg(test)]
mod tests {
    #[test]
    fn the_database_name_of_a_url_is_replaced_and_its_options_kept() {
        use super::with_database;
        assert_eq!(
            with_database("postgres://postgres@127.0.0.1:5432/postgres", "t1"),
            "postgres://postgres@127.0.0.1:5432/t1"
        );
        assert_eq!(
            with_database("postgresql://u:p@h/db?sslmode=disable", "t2"),
            "postgresql://u:p@h/t2?sslmode=disable"
        );
        assert_eq!(
            with_database("postgres://h:5432", "t3"),
            "postgres://h:5432/t3"
        );
    }
}
