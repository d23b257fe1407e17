//! Modbus TCP (tokio-modbus): the client side of the bridge (reads of the mapped registers
//! and bits of the four tables, in as few requests as the map allows, and writes of commands
//! to holding registers and coils) and a register bank served over Modbus TCP (what the
//! wiring robot's PLC emulation exposes).

use std::collections::HashMap;
use std::future::Future;
use std::net::SocketAddr;
use std::sync::Arc;

use parking_lot::Mutex;
use tokio_modbus::client::{Context, Reader, Writer};
use tokio_modbus::{ExceptionCode, Request, Response};

use super::mapping::{Location, Mapping, Point, ReadField, Table};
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
    #[error("modbus {address}: {table}s {first}..{end}: the device answered {code:?}")]
    Exception {
        /// The device.
        address: String,
        /// The table asked.
        table: Table,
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
pub const MAX_READ: u32 = 125;
/// Largest number of bits (coils, discrete inputs) one Modbus read may ask for.
pub const MAX_READ_BITS: u32 = 2000;

/// Groups of ranges `(table, first, count)` covering every read point, each at most
/// [`MAX_READ`] registers (or [`MAX_READ_BITS`] bits), points in one group when they are in
/// the same table and the gap to the previous one is small.
#[must_use]
pub fn read_plan(points: &[Point<ReadField>]) -> Vec<(Table, u16, u16)> {
    let mut ranges: Vec<(Table, u32, u32)> = points
        .iter()
        .filter_map(|p| match p.location {
            Location::Register(t, r) => Some((
                t,
                u32::from(r),
                u32::from(r) + u32::from(p.value_type.registers()),
            )),
            Location::Node(_) => None,
        })
        .collect();
    ranges.sort_unstable_by_key(|&(t, s, e)| (t as u8, s, e));
    let mut out: Vec<(Table, u32, u32)> = Vec::new();
    for (table, start, end) in ranges {
        let max = if table.bits() {
            MAX_READ_BITS
        } else {
            MAX_READ
        };
        match out.last_mut() {
            Some(last) if last.0 == table && start <= last.2 + 8 && end - last.1 <= max => {
                last.2 = last.2.max(end);
            }
            _ => out.push((table, start, end)),
        }
    }
    out.into_iter()
        .filter_map(|(t, s, e)| Some((t, u16::try_from(s).ok()?, u16::try_from(e - s).ok()?)))
        .collect()
}

/// One read request of a table: registers as they are, bits as 0 or 1.
async fn read_range(
    ctx: &mut Context,
    table: Table,
    first: u16,
    count: u16,
) -> Result<Result<Vec<u16>, ExceptionCode>, tokio_modbus::Error> {
    let bits =
        |r: Result<Vec<bool>, ExceptionCode>| r.map(|b| b.into_iter().map(u16::from).collect());
    Ok(match table {
        Table::Holding => ctx.read_holding_registers(first, count).await?,
        Table::Input => ctx.read_input_registers(first, count).await?,
        Table::Coil => bits(ctx.read_coils(first, count).await?),
        Table::Discrete => bits(ctx.read_discrete_inputs(first, count).await?),
    })
}

/// Reads every mapped telemetry point of `m` from the device behind `ctx`, in protocol units.
///
/// # Errors
/// The first failed request.
pub async fn read_all(
    ctx: &mut Context,
    m: &Mapping,
    plan: &[(Table, u16, u16)],
) -> Result<HashMap<ReadField, f64>, ModbusError> {
    let mut words: HashMap<(Table, u16), u16> = HashMap::new();
    for &(table, first, count) in plan {
        let got = read_range(ctx, table, first, count)
            .await
            .map_err(|e| io_error(&m.address, e))?
            .map_err(|code| ModbusError::Exception {
                address: m.address.clone(),
                table,
                first,
                end: u32::from(first) + u32::from(count),
                code,
            })?;
        for (i, w) in got.into_iter().take(usize::from(count)).enumerate() {
            if let Ok(i) = u16::try_from(i) {
                words.insert((table, first.saturating_add(i)), w);
            }
        }
    }
    let mut out = HashMap::new();
    for p in &m.reads {
        let Location::Register(table, r) = p.location else {
            return Err(ModbusError::NotARegister);
        };
        let w: Vec<u16> = (0..p.value_type.registers())
            .filter_map(|k| words.get(&(table, r.saturating_add(k))).copied())
            .collect();
        out.insert(p.field, values::decode(p, &w)?);
    }
    Ok(out)
}

/// Writes `value` (protocol units) to the point's holding registers or coil.
///
/// # Errors
/// A value that does not fit, a read-only table, or a failed request.
pub async fn write_point<F>(
    ctx: &mut Context,
    address: &str,
    p: &Point<F>,
    value: f64,
) -> Result<(), ModbusError> {
    let Location::Register(table, r) = p.location else {
        return Err(ModbusError::NotARegister);
    };
    let words = values::encode(p, value)?;
    let result = match table {
        Table::Coil => ctx.write_single_coil(r, words[0] != 0).await,
        Table::Holding if words.len() == 1 => ctx.write_single_register(r, words[0]).await,
        Table::Holding => ctx.write_multiple_registers(r, &words).await,
        Table::Input | Table::Discrete => Ok(Err(ExceptionCode::IllegalFunction)),
    };
    result
        .map_err(|e| io_error(address, e))?
        .map_err(|code| ModbusError::Exception {
            address: address.to_owned(),
            table,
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

/// The four Modbus tables shared by a Modbus TCP server and the code that owns them (the PLC
/// emulation writes its state, reads its command registers and coils). Bits are kept as
/// 0 or 1. Clients may write holding registers and coils only.
#[derive(Debug, Clone)]
pub struct RegisterBank(Arc<Mutex<[Vec<u16>; 4]>>);

fn slot(table: Table) -> usize {
    match table {
        Table::Holding => 0,
        Table::Input => 1,
        Table::Coil => 2,
        Table::Discrete => 3,
    }
}

impl RegisterBank {
    /// `size` registers (and bits) in each table, all zero.
    #[must_use]
    pub fn new(size: u16) -> Self {
        let t = || vec![0; usize::from(size)];
        Self(Arc::new(Mutex::new([t(), t(), t(), t()])))
    }

    /// Sets values of `table` from `first` (bits: non-zero is 1).
    pub fn set(&self, table: Table, first: u16, words: &[u16]) {
        let mut tables = self.0.lock();
        let regs = &mut tables[slot(table)];
        for (i, w) in words.iter().enumerate() {
            if let Some(r) = regs.get_mut(usize::from(first) + i) {
                *r = if table.bits() { u16::from(*w != 0) } else { *w };
            }
        }
    }

    /// Reads `count` values of `table` from `first`.
    #[must_use]
    pub fn get(&self, table: Table, first: u16, count: u16) -> Option<Vec<u16>> {
        let tables = self.0.lock();
        let (a, b) = (usize::from(first), usize::from(first) + usize::from(count));
        tables[slot(table)].get(a..b).map(<[u16]>::to_vec)
    }

    fn bits(&self, table: Table, first: u16, count: u16) -> Result<Vec<bool>, ExceptionCode> {
        self.get(table, first, count)
            .map(|w| w.into_iter().map(|b| b != 0).collect())
            .ok_or(ExceptionCode::IllegalDataAddress)
    }

    fn write(&self, table: Table, first: u16, words: &[u16]) -> Result<u16, ExceptionCode> {
        let n = u16::try_from(words.len()).map_err(|_| ExceptionCode::IllegalDataValue)?;
        self.get(table, first, n)
            .ok_or(ExceptionCode::IllegalDataAddress)?;
        self.set(table, first, words);
        Ok(n)
    }

    fn handle(&self, req: &Request<'_>) -> Result<Response, ExceptionCode> {
        let regs = |t, first, count| {
            self.get(t, first, count)
                .ok_or(ExceptionCode::IllegalDataAddress)
        };
        match req {
            Request::ReadHoldingRegisters(first, count) => {
                regs(Table::Holding, *first, *count).map(Response::ReadHoldingRegisters)
            }
            Request::ReadInputRegisters(first, count) => {
                regs(Table::Input, *first, *count).map(Response::ReadInputRegisters)
            }
            Request::ReadCoils(first, count) => self
                .bits(Table::Coil, *first, *count)
                .map(Response::ReadCoils),
            Request::ReadDiscreteInputs(first, count) => self
                .bits(Table::Discrete, *first, *count)
                .map(Response::ReadDiscreteInputs),
            Request::WriteSingleRegister(r, w) => {
                self.write(Table::Holding, *r, &[*w])?;
                Ok(Response::WriteSingleRegister(*r, *w))
            }
            Request::WriteMultipleRegisters(first, words) => {
                let n = self.write(Table::Holding, *first, words)?;
                Ok(Response::WriteMultipleRegisters(*first, n))
            }
            Request::WriteSingleCoil(r, b) => {
                self.write(Table::Coil, *r, &[u16::from(*b)])?;
                Ok(Response::WriteSingleCoil(*r, *b))
            }
            Request::WriteMultipleCoils(first, bits) => {
                let words: Vec<u16> = bits.iter().map(|b| u16::from(*b)).collect();
                let n = self.write(Table::Coil, *first, &words)?;
                Ok(Response::WriteMultipleCoils(*first, n))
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
        assert_eq!(
            read_plan(&m.reads),
            vec![(Table::Holding, 0, 5), (Table::Holding, 200, 1)]
        );
        // Tables are read separately; bits in their own requests.
        let m = parse(&MAP.replace(
            "register = 200\ntype = \"bool\"",
            "register = 3\ntable = \"discrete\"",
        ))
        .unwrap();
        assert_eq!(
            read_plan(&m.reads),
            vec![(Table::Holding, 0, 5), (Table::Discrete, 3, 1)]
        );
    }

    #[tokio::test(flavor = "multi_thread")]
    async fn the_client_reads_and_writes_a_served_register_bank() {
        let listener = tokio::net::TcpListener::bind("127.0.0.1:0").await.unwrap();
        let addr = listener.local_addr().unwrap();
        let bank = RegisterBank::new(256);
        let rail = (1234.5f32).to_bits();
        bank.set(
            Table::Holding,
            0,
            &[(rail >> 16) as u16, (rail & 0xffff) as u16],
        );
        bank.set(Table::Holding, 4, &[425]);
        bank.set(Table::Holding, 200, &[1]);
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
            bank.get(Table::Holding, 100, 2).unwrap(),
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
        assert!(e.to_string().contains("holding registers 300..301"), "{e}");

        // Input registers, coils and discrete inputs; a command to a coil.
        let tables = format!(
            r#"robot = "w-1"
kind = "wiring7"
source = "modbus"
address = "{addr}"
[[read]]
field = "joints.position.joint1"
register = 0
table = "input"
type = "f32"
order = "dcba"
unit = "deg"
[[read]]
field = "status.manual"
register = 7
table = "discrete"
[[read]]
field = "status.moving"
register = 2
table = "coil"
[[write]]
field = "cmd.estop"
register = 9
table = "coil"
"#
        );
        let t = parse(&tables).unwrap();
        let ninety = 90.0f32.to_bits();
        let (hi, lo) = ((ninety >> 16) as u16, (ninety & 0xffff) as u16);
        bank.set(Table::Input, 0, &[lo.swap_bytes(), hi.swap_bytes()]);
        bank.set(Table::Discrete, 7, &[1]);
        bank.set(Table::Coil, 2, &[1]);
        let v = read_all(&mut ctx, &t, &read_plan(&t.reads)).await.unwrap();
        assert!((v[&ReadField::JointPosition(1)] - std::f64::consts::FRAC_PI_2).abs() < 1e-6);
        assert!((v[&ReadField::Manual] - 1.0).abs() < f64::EPSILON);
        assert!((v[&ReadField::Moving] - 1.0).abs() < f64::EPSILON);
        write_point(&mut ctx, &t.address, &t.writes[0], 1.0)
            .await
            .unwrap();
        assert_eq!(bank.get(Table::Coil, 9, 1).unwrap(), vec![1]);
        assert_eq!(bank.get(Table::Holding, 9, 1).unwrap(), vec![0]);
        let _ = stop.send(());
        server.await.unwrap().unwrap();
    }
}
