#!/usr/bin/env node
// Independent check of lgmd's MAVLink v2 encoder with node-mavlink (ArduPilot's parser).
//
//   node check.cjs file PACKETS.bin EXPECTED.jsonl
//     Parses PACKETS.bin and compares every packet with the line of EXPECTED.jsonl of the same
//     index: {"msgid":..,"seq":..,"sys":..,"comp":..,"fields":{name: value}} (floats as exact doubles).
//   node check.cjs udp RECORDS.csv SYSID COMPID
//     Listens on 127.0.0.1 (an ephemeral port, printed as "port N"), until a datagram "END";
//     then checks the stream against the records `lgmd detect` printed to RECORDS.csv.
//
// Prints one summary line and exits 0 only if node-mavlink saw no CRC error, no unknown message
// and every value matched.
'use strict'
const fs = require('node:fs')
const dgram = require('node:dgram')
const { Readable } = require('node:stream')
const { MavLinkPacketSplitter, MavLinkPacketParser, minimal, common } = require('node-mavlink')

const REGISTRY = { ...minimal.REGISTRY, ...common.REGISTRY }
const failures = []
function fail(message) {
  if (failures.length < 20) console.error('check.cjs: ' + message)
  failures.push(message)
}

// Parses a byte stream (all datagrams concatenated) into decoded messages.
function parse(buffers, done) {
  const splitter = new MavLinkPacketSplitter()
  const parser = new MavLinkPacketParser()
  const packets = []
  const stream = Readable.from(buffers).pipe(splitter).pipe(parser)
  stream.on('data', packet => {
    const clazz = REGISTRY[packet.header.msgid]
    packets.push({ header: packet.header, data: clazz ? packet.protocol.data(packet.payload, clazz) : null })
  })
  stream.on('end', () => done(packets, splitter))
}

function finish(packets, splitter, what) {
  if (splitter.invalidPackages !== 0) fail(`${splitter.invalidPackages} packets with a CRC error`)
  if (splitter.unknownPackagesCount !== 0) fail(`${splitter.unknownPackagesCount} packets of unknown id`)
  console.log(`node-mavlink: ${packets.length} packets (${what}), ${splitter.invalidPackages} CRC errors, ` +
              `${splitter.unknownPackagesCount} unknown, ${failures.length} mismatches`)
  process.exit(failures.length === 0 && packets.length > 0 ? 0 : 1)
}

function checkFile(binPath, expectedPath) {
  const expected = fs.readFileSync(expectedPath, 'utf8').split('\n').filter(l => l).map(l => JSON.parse(l))
  parse([fs.readFileSync(binPath)], (packets, splitter) => {
    if (packets.length !== expected.length) fail(`${packets.length} packets, expected ${expected.length}`)
    packets.forEach((p, i) => {
      const e = expected[i]
      if (!e) return
      const h = p.header
      if (h.magic !== 0xfd) fail(`packet ${i}: not MAVLink 2`)
      if (h.msgid !== e.msgid || h.seq !== e.seq || h.sysid !== e.sys || h.compid !== e.comp) {
        fail(`packet ${i}: header ${JSON.stringify(h)} != ${JSON.stringify(e)}`)
      }
      for (const [name, value] of Object.entries(e.fields)) {
        if (!p.data || p.data[name] !== value) {
          fail(`packet ${i} (msgid ${e.msgid}): ${name} = ${p.data && p.data[name]}, expected ${value}`)
        }
      }
    })
    finish(packets, splitter, 'file')
  })
}

function readRecords(csvPath) {
  const lines = fs.readFileSync(csvPath, 'utf8').split('\n').filter(l => l)
  const names = lines[0].split(',')
  return lines.slice(1).map(line => {
    const cells = line.split(',')
    const r = {}
    names.forEach((n, i) => { r[n] = cells[i] })
    return { K: parseFloat(r.K), kappa: parseFloat(r.kappa), ffi: parseFloat(r.ffi), collision: r.collision === '1' || r.collision === 'true' }
  })
}

function checkUdp(csvPath, sysid, compid) {
  const socket = dgram.createSocket('udp4')
  const datagrams = []
  socket.on('message', msg => {
    if (msg.toString() === 'END') {
      socket.close()
      verifyStream(datagrams, readRecords(csvPath), sysid, compid)
      return
    }
    datagrams.push(Buffer.from(msg))
  })
  socket.bind(0, '127.0.0.1', () => {
    try { socket.setRecvBufferSize(4 * 1024 * 1024) } catch (e) { /* capped by net.core.rmem_max */ }
    console.log(`port ${socket.address().port}`)
  })
}

function verifyStream(datagrams, records, sysid, compid) {
  parse(datagrams, (packets, splitter) => {
    if (datagrams.length !== records.length) fail(`${datagrams.length} datagrams for ${records.length} records`)
    let seq = 0
    let r = -1
    let heartbeats = 0
    for (const p of packets) {
      const h = p.header
      if (h.seq !== seq % 256) fail(`seq ${h.seq}, expected ${seq % 256}`)
      if (h.sysid !== sysid || h.compid !== compid) fail(`ids ${h.sysid}/${h.compid}`)
      seq++
      const d = p.data
      switch (h.msgid) {
        case 0:
          heartbeats++
          if (d.type !== 18 || d.autopilot !== 8 || d.systemStatus !== 4 || d.mavlinkVersion !== 3) {
            fail(`heartbeat ${JSON.stringify(d)}`)
          }
          break
        case 251:
          if (d.name === 'LGMD') {
            r++
            const want = Math.fround(100 * Math.fround(records[r].kappa))
            if (d.value !== want) fail(`record ${r}: LGMD ${d.value}, expected ${want}`)
          } else if (d.name === 'FFI') {
            if (d.value !== Math.fround(records[r].ffi)) fail(`record ${r}: FFI ${d.value}`)
          } else {
            fail(`NAMED_VALUE_FLOAT name ${JSON.stringify(d.name)}`)
          }
          break
        case 250: {
          const rec = records[r]
          if (d.name !== 'LGMD' || d.x !== Math.fround(rec.K) || d.y !== Math.fround(rec.kappa) ||
              d.z !== Math.fround(rec.ffi)) {
            fail(`record ${r}: DEBUG_VECT ${JSON.stringify(d)}`)
          }
          break
        }
        case 132:
          if (!records[r].collision) fail(`record ${r}: DISTANCE_SENSOR without a collision`)
          if (d.orientation !== 0 || d.currentDistance !== 100 || d.minDistance !== 10 || d.maxDistance !== 400) {
            fail(`record ${r}: DISTANCE_SENSOR ${JSON.stringify(d)}`)
          }
          records[r].seenDistance = true
          break
        default:
          fail(`unexpected msgid ${h.msgid}`)
      }
    }
    if (r + 1 !== records.length) fail(`${r + 1} LGMD values for ${records.length} records`)
    if (heartbeats < 1) fail('no heartbeat')
    records.forEach((rec, i) => { if (rec.collision && !rec.seenDistance) fail(`record ${i}: no DISTANCE_SENSOR`) })
    finish(packets, splitter, `udp, ${datagrams.length} datagrams, ${heartbeats} heartbeats`)
  })
}

const [mode, a, b, c] = process.argv.slice(2)
if (mode === 'file') checkFile(a, b)
else if (mode === 'udp') checkUdp(a, Number(b), Number(c))
else { console.error('usage: check.cjs file PACKETS.bin EXPECTED.jsonl | udp RECORDS.csv SYSID COMPID'); process.exit(2) }
