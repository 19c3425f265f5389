-- The soak's client mix, driven by bench/load/soak.py:
--   wrk -t4 -c4 -d610s --timeout 60s -s bench/load/soak.lua http://127.0.0.1:PORT \
--       -- MAP_FILE SECONDS DELAY_MS
-- Run it with one connection per thread (-t N -c N): a thread then has one
-- request in flight at a time, so each response belongs to the request the
-- thread sent last, and the client can count every answer by the route label
-- the server uses in /metrics. After SECONDS a thread stops at its next
-- answer, so no request is left in flight that the server would count and the
-- client would not.

local plan_body
local stop_at
local pause_ms
local pending = {}  -- ids of async plans not seen finished yet
local sent_kind

-- Each kind: the request, the route label /metrics gives it, and the statuses
-- that are a success for it. 503 on a plan is the deliberate queue-full answer.
local kinds = {
  plan_sync = {method = "POST", route = "/v1/plans", ok = {[200] = true, [503] = true}},
  plan_async = {method = "POST", route = "/v1/plans", ok = {[202] = true, [503] = true}},
  get_plan = {method = "GET", route = "/v1/plans/{id}", ok = {[200] = true}},
  delete_plan = {method = "DELETE", route = "/v1/plans/{id}", ok = {[204] = true}},
  list_plans = {method = "GET", route = "/v1/plans", ok = {[200] = true}},
  healthz = {method = "GET", route = "/healthz", ok = {[200] = true}},
  bad_json = {method = "POST", route = "/v1/plans", ok = {[400] = true}},
  wrong_media_type = {method = "POST", route = "/v1/plans", ok = {[415] = true}},
  unknown_route = {method = "GET", route = "/v1/{unknown}", ok = {[404] = true}},
  missing_file = {method = "GET", route = "/{file}", ok = {[404] = true}},
  missing_plan = {method = "GET", route = "/v1/plans/{id}", ok = {[404] = true}},
  wrong_method = {method = "PUT", route = "/v1/plans", ok = {[405] = true}},
}

-- One cycle of the mix. Every other request follows up an async plan when
-- one is pending: a GET until it is finished, then its DELETE.
local cycle = {"plan_sync", "healthz", "plan_async", "bad_json", "healthz", "unknown_route", "list_plans",
               "plan_async", "missing_plan", "healthz", "wrong_media_type", "missing_file", "wrong_method"}
local position = 0

-- Read by soak.py through done(): requests by "METHOD ROUTE STATUS", and by kind.
counts = {}
failures = {}
async_accepted = 0
async_done = 0
async_failed = 0
deleted = 0

local threads = {}

function setup(thread)
  thread:set("thread_index", #threads)
  table.insert(threads, thread)
end

function init(args)
  local file = assert(io.open(args[1], "rb"))
  plan_body = file:read("*a")
  file:close()
  stop_at = os.time() + tonumber(args[2])
  pause_ms = tonumber(args[3] or "20")
  -- Threads start at different points of the cycle, so their mixes overlap.
  position = (thread_index or 0) * 3
end

function delay()
  return pause_ms
end

local json_headers = {["Content-Type"] = "application/json"}
local async_headers = {["Content-Type"] = "application/json", ["Prefer"] = "respond-async"}

local function build(kind, id)
  if kind == "plan_sync" then return wrk.format("POST", "/v1/plans", json_headers, plan_body) end
  if kind == "plan_async" then return wrk.format("POST", "/v1/plans", async_headers, plan_body) end
  if kind == "get_plan" then return wrk.format("GET", "/v1/plans/" .. id) end
  if kind == "delete_plan" then return wrk.format("DELETE", "/v1/plans/" .. id) end
  if kind == "list_plans" then return wrk.format("GET", "/v1/plans?limit=5") end
  if kind == "healthz" then return wrk.format("GET", "/healthz") end
  if kind == "bad_json" then return wrk.format("POST", "/v1/plans", json_headers, '{"map": {"rows": 3,') end
  if kind == "wrong_media_type" then
    return wrk.format("POST", "/v1/plans", {["Content-Type"] = "text/plain"}, plan_body)
  end
  if kind == "unknown_route" then return wrk.format("GET", "/v1/no-such-route") end
  if kind == "missing_file" then return wrk.format("GET", "/no-such-file.txt") end
  if kind == "missing_plan" then return wrk.format("GET", "/v1/plans/no-such-plan") end
  if kind == "wrong_method" then return wrk.format("PUT", "/v1/plans", json_headers, "{}") end
  error("unknown request kind " .. kind)
end

local sent_id
local followed_up = false

function request()
  local head = pending[1]
  followed_up = head ~= nil and not followed_up
  if followed_up then
    sent_kind = head.finished and "delete_plan" or "get_plan"
    sent_id = head.id
    table.remove(pending, 1)
  else
    position = position % #cycle + 1
    sent_kind = cycle[position]
    sent_id = nil
  end
  return build(sent_kind, sent_id)
end

local function count(key, table_of_counts)
  table_of_counts[key] = (table_of_counts[key] or 0) + 1
end

local function follow_async(status, headers, body)
  if sent_kind == "plan_async" and status == 202 then
    async_accepted = async_accepted + 1
    local location = headers["Location"] or ""
    table.insert(pending, {id = location:match("/v1/plans/(.+)$"), finished = false})
  elseif sent_kind == "get_plan" and status == 200 then
    local state = body:match('"status"%s*:%s*"(%a+)"')
    if state == "done" or state == "failed" then
      if state == "done" then async_done = async_done + 1 else async_failed = async_failed + 1 end
      table.insert(pending, {id = sent_id, finished = true})
    else
      -- Still queued or running: ask again at a later follow-up.
      table.insert(pending, {id = sent_id, finished = false})
    end
  elseif sent_kind == "delete_plan" and status == 204 then
    deleted = deleted + 1
  end
end

function response(status, headers, body)
  local kind = kinds[sent_kind]
  count(kind.method .. " " .. kind.route .. " " .. status, counts)
  if not kind.ok[status] then count(sent_kind .. " " .. status, failures) end
  follow_async(status, headers, body)
  if os.time() >= stop_at then wrk.thread:stop() end
end

function done(summary, latency, requests)
  local totals = {async_accepted = 0, async_done = 0, async_failed = 0, deleted = 0}
  local all_counts, all_failures = {}, {}
  for _, thread in ipairs(threads) do
    for key, n in pairs(thread:get("counts")) do all_counts[key] = (all_counts[key] or 0) + n end
    for key, n in pairs(thread:get("failures")) do all_failures[key] = (all_failures[key] or 0) + n end
    for key, _ in pairs(totals) do totals[key] = totals[key] + thread:get(key) end
  end
  -- Machine-readable lines for soak.py.
  for key, n in pairs(all_counts) do io.write(string.format("count %s %d\n", key, n)) end
  for key, n in pairs(all_failures) do io.write(string.format("failure %s %d\n", key, n)) end
  for key, n in pairs(totals) do io.write(string.format("total %s %d\n", key, n)) end
  local e = summary.errors
  io.write(string.format("socket_errors connect=%d read=%d write=%d timeout=%d\n", e.connect, e.read, e.write,
    e.timeout))
  io.write(string.format("summary requests=%d wrk_run_s=%.1f p50_ms=%.2f p99_ms=%.2f max_ms=%.2f\n",
    summary.requests, summary.duration / 1e6, latency:percentile(50) / 1000, latency:percentile(99) / 1000,
    latency.max / 1000))
end
