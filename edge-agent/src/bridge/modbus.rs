//! Modbus TCP (tokio-modbus): the client side of the bridge (reads of the mapped holding
//! registers, in as few requests as the map allows, and writes of commands) and a register
//! bank served over Modbus TCP (what the wiring robot's PLC emulation exposes).

use std::collections::HashMap;
use std::future::Future;
use std::net::SocketAddr;
use std::sync::Arc;

use parking_lot::Mutex;
use tokio_modbus::client::{Context, Reader, Writer};
use tokio_modbus::{ExceptionCode, Request, Response};

use super::mapping::{Location, Mapping, Point, ReadField};
use super::values::{self, ValueError};

/// A Modbus request that failed.
#[derive(Debug, thiserror::Error)]
pub enum ModbusError {
    /// No connection, or it broke.
    #[error("modbus {address}: {source}")]
    Io {
        /// The device.
        address: String,
        /// What the transport said.
        #[source]
        source: std::io::Error,
    },
    /// The device answered with an exception.
    #[error("modbus {address}: registers {first}..{end}: the device answered {code:?}")]
    Exception {
        /// The device.
        address: String,
        /// First register asked.
        first: u16,
        /// One past the last.
        end: u32,
        /// The exception.
        code: ExceptionCode,
    },
    /// A value that does not fit its register.
    #[error(transparent)]
    Value(#[from] ValueError),
    /// The mapping has no register for this point (an OPC UA mapping).
    #[error("a point without a register in a Modbus mapping")]
    NotARegister,
}

/// Largest number of registers one Modbus read may ask for.
const MAX_READ: u32 = 125;

/// Groups of register ranges `(first, count)` covering every read point, each at most
/// [`MAX_READ`] registers, points in one group when the gap to the previous one is small.
#[must_use]
pub fn read_plan(points: &[Point<ReadField>]) -> Vec<(u16, u16)> {
    let mut ranges: Vec<(u32, u32)> = points
        .iter()
        .filter_map(|p| match p.location {
            Location::Register(r) => Some((
                u32::from(r),
                u32::from(r) + u32::from(p.value_type.registers()),
            )),
            Location::Node(_) => None,
        })
        .collect();
    ranges.sort_unstable();
    let mut out: Vec<(u32, u32)> = Vec::new();
    for (start, end) in ranges {
        match out.last_mut() {
            Some(last) if start <= last.1 + 8 && end - last.0 <= MAX_READ => {
                last.1 = last.1.max(end);
            }
            _ => out.push((start, end)),
        }
    }
    out.into_iter()
        .filter_map(|(s, e)| Some((u16::try_from(s).ok()?, u16::try_from(e - s).ok()?)))
        .collect()
}

/// Reads every mapped telemetry point of `m` from the device behind `ctx`, in protocol units.
///
/// # Errors
/// The first failed request.
pub async fn read_all(
    ctx: &mut Context,
    m: &Mapping,
    plan: &[(u16, u16)],
) -> Result<HashMap<ReadField, f64>, ModbusError> {
    let mut words: HashMap<u16, u16> = HashMap::new();
    for &(first, count) in plan {
        let got = ctx
            .read_holding_registers(first, count)
            .await
            .map_err(|e| io_error(&m.address, e))?
            .map_err(|code| ModbusError::Exception {
                address: m.address.clone(),
                first,
                end: u32::from(first) + u32::from(count),
                code,
            })?;
        for (i, w) in got.into_iter().enumerate() {
            if let Ok(i) = u16::try_from(i) {
                words.insert(first.saturating_add(i), w);
            }
        }
    }
    let mut out = HashMap::new();
    for p in &m.reads {
        let Location::Register(r) = p.location else {
            return Err(ModbusError::NotARegister);
        };
        let w: Vec<u16> = (0..p.value_type.registers())
            .filter_map(|k| words.get(&r.saturating_add(k)).copied())
            .collect();
        out.insert(p.field, values::decode(p, &w)?);
    }
    Ok(out)
}

/// Writes `value` (protocol units) to the point's registers.
///
/// # Errors
/// A value that does not fit, or a failed request.
pub async fn write_point<F>(
    ctx: &mut Context,
    address: &str,
    p: &Point<F>,
    value: f64,
) -> Result<(), ModbusError> {
    let Location::Register(r) = p.location else {
        return Err(ModbusError::NotARegister);
    };
    let words = values::encode(p, value)?;
    let result = if words.len() == 1 {
        ctx.write_single_register(r, words[0]).await
    } else {
        ctx.write_multiple_registers(r, &words).await
    };
    result
        .map_err(|e| io_error(address, e))?
        .map_err(|code| ModbusError::Exception {
            address: address.to_owned(),
            first: r,
            end: u32::from(r) + words.len() as u32,
            code,
        })
}

fn io_error(address: &str, e: tokio_modbus::Error) -> ModbusError {
    let source = match e {
        tokio_modbus::Error::Transport(io) => io,
        other @ tokio_modbus::Error::Protocol(_) => std::io::Error::other(other.to_string()),
    };
    ModbusError::Io {
        address: address.to_owned(),
        source,
    }
}

/// Holding registers shared by a Modbus TCP server and the code that owns them (the PLC
/// emulation writes its state, reads its command registers).
#[derive(Debug, Clone)]
pub struct RegisterBank(Arc<Mutex<Vec<u16>>>);

impl RegisterBank {
    /// `size` registers, all zero.
    #[must_use]
    pub fn new(size: u16) -> Self {
        Self(Arc::new(Mutex::new(vec![0; usize::from(size)])))
    }

    /// Sets registers from `first`.
    pub fn set(&self, first: u16, words: &[u16]) {
        let mut regs = self.0.lock();
        for (i, w) in words.iter().enumerate() {
            if let Some(r) = regs.get_mut(usize::from(first) + i) {
                *r = *w;
            }
        }
    }

    /// Reads `count` registers from `first`.
    #[must_use]
    pub fn get(&self, first: u16, count: u16) -> Option<Vec<u16>> {
        let regs = self.0.lock();
        let (a, b) = (usize::from(first), usize::from(first) + usize::from(count));
        regs.get(a..b).map(<[u16]>::to_vec)
    }

    fn handle(&self, req: &Request<'_>) -> Result<Response, ExceptionCode> {
        match req {
            Request::ReadHoldingRegisters(first, count) => self
                .get(*first, *count)
                .map(Response::ReadHoldingRegisters)
                .ok_or(ExceptionCode::IllegalDataAddress),
            Request::WriteSingleRegister(r, w) => {
                self.get(*r, 1).ok_or(ExceptionCode::IllegalDataAddress)?;
                self.set(*r, &[*w]);
                Ok(Response::WriteSingleRegister(*r, *w))
            }
            Request::WriteMultipleRegisters(first, words) => {
                let n = u16::try_from(words.len()).map_err(|_| ExceptionCode::IllegalDataValue)?;
                self.get(*first, n)
                    .ok_or(ExceptionCode::IllegalDataAddress)?;
                self.set(*first, words);
                Ok(Response::WriteMultipleRegisters(*first, n))
            }
            _ => Err(ExceptionCode::IllegalFunction),
        }
    }

    /// Serves the bank over Modbus TCP on `listener` until `shutdown` resolves.
    ///
    /// # Errors
    /// The listener failed.
    pub async fn serve(
        self,
        listener: tokio::net::TcpListener,
        shutdown: impl Future<Output = ()>,
    ) -> std::io::Result<()> {
        let server = tokio_modbus::server::tcp::Server::new(listener);
        let on_connected = |stream, addr: SocketAddr| {
            let bank = self.clone();
            async move {
                tokio_modbus::server::tcp::accept_tcp_connection(stream, addr, move |_| {
                    Ok(Some(BankService(bank.clone())))
                })
            }
        };
        let on_error = |e| tracing::warn!("modbus server: {e}");
        tokio::select! {
            r = server.serve(&on_connected, on_error) => r,
            () = shutdown => Ok(()),
        }
    }
}

struct BankService(RegisterBank);

impl tokio_modbus::server::Service for BankService {
    type Request = Request<'static>;
    type Response = Response;
    type Exception = ExceptionCode;
    type Future = std::future::Ready<Result<Response, ExceptionCode>>;

    fn call(&self, req: Self::Request) -> Self::Future {
        std::future::ready(self.0.handle(&req))
    }
}

#[cfg(test)]
mod tests {
    use super::super::mapping::{parse, WriteField};
    use super::*;

    const MAP: &str = r#"robot = "w-1"
kind = "wiring7"
source = "modbus"
address = "127.0.0.1:5020"
[[read]]
field = "joints.position.rail"
register = 0
type = "f32"
unit = "mm"
[[read]]
field = "gripper.current_ma"
register = 4
scale = 0.1
unit = "ma"
[[read]]
field = "status.estop"
register = 200
type = "bool"
[[write]]
field = "cmd.goal.rail"
register = 100
type = "i32"
order = "little"
unit = "mm"
"#;

    #[test]
    fn reads_are_grouped_into_few_requests() {
        let m = parse(MAP).unwrap();
        assert_eq!(read_plan(&m.reads), vec![(0, 5), (200, 1)]);
    }

    #[tokio::test(flavor = "multi_thread")]
    async fn the_client_reads_and_writes_a_served_register_bank() {
        let listener = tokio::net::TcpListener::bind("127.0.0.1:0").await.unwrap();
        let addr = listener.local_addr().unwrap();
        let bank = RegisterBank::new(256);
        let rail = (1234.5f32).to_bits();
        bank.set(0, &[(rail >> 16) as u16, (rail & 0xffff) as u16]);
        bank.set(4, &[425]);
        bank.set(200, &[1]);
        let (stop, stopped) = tokio::sync::oneshot::channel::<()>();
        let server = tokio::spawn(bank.clone().serve(listener, async {
            let _ = stopped.await;
        }));
        let m = parse(&MAP.replace("127.0.0.1:5020", &addr.to_string())).unwrap();
        let mut ctx = tokio_modbus::client::tcp::connect(addr).await.unwrap();
        let v = read_all(&mut ctx, &m, &read_plan(&m.reads)).await.unwrap();
        assert!((v[&ReadField::JointPosition(0)] - 1.2345).abs() < 1e-6);
        assert!((v[&ReadField::GripperCurrent] - 42.5).abs() < 1e-9);
        assert!((v[&ReadField::Estop] - 1.0).abs() < f64::EPSILON);
        let goal = &m.writes[0];
        assert_eq!(goal.field, WriteField::Goal(0));
        write_point(&mut ctx, &m.address, goal, -0.25)
            .await
            .unwrap();
        // -250 mm as a little-endian i32: low word first.
        assert_eq!(
            bank.get(100, 2).unwrap(),
            vec![(0xffff_ff06_u32 & 0xffff) as u16, 0xffff]
        );
        // A register outside the bank is the device's exception, named.
        let far = parse(
            &MAP.replace("register = 200", "register = 300")
                .replace("127.0.0.1:5020", &addr.to_string()),
        )
        .unwrap();
        let e = read_all(&mut ctx, &far, &read_plan(&far.reads))
            .await
            .unwrap_err();
        assert!(e.to_string().contains("300..301"), "{e}");
        let _ = stop.send(());
        server.await.unwrap().unwrap();
    }
}
